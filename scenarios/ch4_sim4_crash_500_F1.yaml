# Thesis 4.3.1, simulation 4 (Fig 4.6; Appendix C.4 "Simulation 4"): F1 = 1 N drives the tool into a
# 500 N/mm wall. The thesis: beta becomes one at the crash, control passes to F2, F2 is brought down
# to a low value and the robot stops; on stiff walls F2 still gets large first, because the force
# grows by k·v·Ts for every sample of delay before the controller reacts.
# Settings as in ch4_sim1_crash_10_F1.yaml (same reasons): Fmod with the thesis's parameters, the
# wall 5 mm along TCP +z (met at the steady 10 mm/s), only that direction controlled, a 0.05 N
# deadband.
# The operator pushes for 9.4 s (from 0.1 s, at least 8 s after the impact) and lets go at 9.5 s:
# long enough to see chattering (issue: the first round's 1.5 s runs hid it).
name: ch4_sim4_crash_500_F1
description: "Fmod, F1 = 1 N into a 500 N/mm wall (thesis 4.3.1 simulation 4)"
duration: 10.5
controller: {type: fmod}
wall: {preset: stiff500, distance_mm: 5, direction: [0, 0, 1]}
safety_zone: {ctrldir: [0, 0, 1]}
sensors: {deadband_N: 0.05}
operator:
  F1: [{t: 0.1, force: [0, 0, 1]}, {t: 9.5, force: [0, 0, 0]}]
# As sims 1-3, for the nominal impact phase only (the sweep's first variant): the others differ
# by where in a control sample the impact falls, which the figures and results.csv compare.
video:
  - {name: video, variants: first}
  - {name: impact, camera: wall_side, slowmo: 10, window: impact, variants: first}
expect:
  # Steady speed F1/d = 10 mm/s before the wall. No upper bound: the arm rebounds elastically from
  # a wall stiffer than itself (see ch4_sim5_crash_500_F15.yaml) and briefly moves faster.
  max_tcp_speed_mm_s: {min: 9.8}
  # The thesis's force build-up: k·v·Ts per sample; contact begins within a sample and the reaction
  # arrives one delay sample later: <= 1.1·k·(F1/d)·Ts·(1 + delay) = 44 N (10 % for the TCP's speed
  # overshoot). At least the delay sample's k·v·Ts·delay = 20 N = Fmax, so the Fmax exception hands
  # control to F2 at once.
  peak_F2_N: {min: 20, max: 44}
  max_beta: {min: 0.99}
  # The thesis's claim holds on the physics while holding: no loss, F2 light but present (the
  # hold window from 1 s after the first contact until the operator lets go).
  hold_s: {min: 7.5}
  contact_losses_holding: {max: 0}
  min_F2_holding_N: {min: 0.05}
  max_F2_holding_N: {max: 8}
  # Physics, not the thesis: the 1,000 N/mm arm is twice as soft as this wall, so the crash force
  # (35 N) compresses the arm more than the wall and it springs the tool off as the controller
  # backs off: 2 or 3 losses within 0.08 s of the first contact over the 11 impact phases
  # (measured), where the thesis's two allow at most 2. The rigid twin
  # (ch4_sim4_crash_500_F1_rigid.yaml) meets 2.
  contact_losses_settling: {max: 3}
sweep:
  # The impact phase: the wall moved over one control sample of travel (0.04 mm at 10 mm/s) in
  # 11 steps, so the impact falls at every point of a sample.
  wall.distance_mm: [5, 5.004, 5.008, 5.012, 5.016, 5.02, 5.024, 5.028, 5.032, 5.036, 5.04]
