# Thesis 4.3.1, simulation 5 (Fig 4.6; Appendix C.4 "Simulation 5"): F1 = 15 N drives the tool into
# a 500 N/mm wall at dvmax = 100 mm/s. The thesis: beta becomes one and control passes to F2; F2
# gets large first ("the increase of force for each sample delay is 200 N" = k·dvmax·Ts), then is
# "reduced relatively fast after the impact" and the robot stops.
# Settings as in ch4_sim2_crash_10_F15.yaml (same reasons): Fmod with the thesis's parameters, the
# wall 20 mm along TCP +z (met at dvmax), only that direction controlled, a 0.05 N deadband.
# Physics differs from the thesis's rigid model here: the simulated arm is elastic, 1,000 N/mm
# along the tool axis at this pose (scenes/README.md), half this wall's stiffness, so the crash
# force compresses the arm more than the wall and the arm springs the tool off the wall once the
# controller backs off. The rigid model with the same controller code
# (ch4_sim5_crash_500_F15_rigid.yaml) keeps contact at every impact phase. After a loss with
# beta = 1 the robot stands for (1 - beta_restrict)·nbrsamples·Ts = 0.2 s (F2 == 0 with beta > 0.9
# stops it), then creeps back and touches again.
# The operator pushes for 9.4 s (from 0.1 s, at least 8 s after the impact) and lets go at 9.5 s:
# long enough to see chattering (issue: the first round's 1.5 s runs hid it).
name: ch4_sim5_crash_500_F15
description: "Fmod, F1 = 15 N into a 500 N/mm wall (thesis 4.3.1 simulation 5)"
duration: 10.5
controller: {type: fmod}
wall: {preset: stiff500, distance_mm: 20, direction: [0, 0, 1]}
safety_zone: {ctrldir: [0, 0, 1]}
sensors: {deadband_N: 0.05}
operator:
  F1: [{t: 0.1, force: [0, 0, 15]}, {t: 9.5, force: [0, 0, 0]}]
# As sims 1-3, for the nominal impact phase only (the sweep's first variant): the others differ
# by where in a control sample the impact falls, which the figures and results.csv compare.
video:
  - {name: video, variants: first}
  - {name: impact, camera: wall_side, slowmo: 10, window: impact, variants: first}
expect:
  # Impact at dvmax = 100 mm/s. No upper bound: the arm's rebound (see above).
  max_tcp_speed_mm_s: {min: 95}
  # k·v·Ts per sample of delay: contact starts within a sample, the reaction arrives one delay
  # sample later: <= 1.1·k·dvmax·Ts·(1 + delay) = 440 N (10 % for the TCP's speed overshoot); at
  # least Fmax, so the exceptions set beta = 1 at once.
  peak_F2_N: {min: 20, max: 440}
  max_beta: {min: 0.99}
  # Physics, not the thesis: the 1,000 N/mm arm is twice as soft as this wall. The crash force
  # (250-335 N over the impact phases) compresses the arm 0.3 mm; when Fmod backs off it springs
  # the tool off the wall (2-5 losses within 0.2 s of the impact, measured), and once contact is
  # lost with beta = 1 the thesis controller taps the wall again: 0-2 losses in the hold window
  # over the 11 impact phases, F2 between 0 and 3.3 N (measured; the count moves with the smallest
  # change of the dynamics, 0-4 in an earlier build, hence the allowance of 4). The thesis's
  # bounds (no loss, F2 >= 0.05 N while holding) hold on its own rigid model,
  # ch4_sim5_crash_500_F15_rigid.yaml, at every phase; on the physics not at every phase even with
  # a far stiffer arm (README, "Convergence").
  hold_s: {min: 7.5}
  contact_losses_settling: {max: 5}
  contact_losses_holding: {max: 4}
  max_F2_holding_N: {max: 8}
sweep:
  # The impact phase: the wall moved over one control sample of travel (0.4 mm at 100 mm/s) in
  # 11 steps, so the impact falls at every point of a sample.
  wall.distance_mm: [20, 20.04, 20.08, 20.12, 20.16, 20.2, 20.24, 20.28, 20.32, 20.36, 20.4]
