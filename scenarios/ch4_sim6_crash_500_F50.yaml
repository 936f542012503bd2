# Thesis 4.3.1, simulation 6 (Fig 4.6; Appendix C.4 "Simulation 6"): F1 = 50 N drives the tool into
# a 500 N/mm wall at dvmax = 100 mm/s, the hardest crash of the six. The thesis: beta becomes one
# and control passes to F2; F2 gets large first (200 N per sample of delay = k·dvmax·Ts), then is
# reduced relatively fast and the robot stops. baseline_impedance_crash_500_F50.yaml runs the same
# crash with the one-sensor impedance controller.
# Settings as in ch4_sim5_crash_500_F15.yaml, and the same physics difference from the thesis's
# rigid model: the elastic arm (1,000 N/mm) is softer than this wall, springs off after the crash
# and taps on it again, each tap at least 0.2 s after the last loss.
# The operator pushes for 9.4 s (from 0.1 s, at least 8 s after the impact) and lets go at 9.5 s:
# long enough to see chattering (issue: the first round's 1.5 s runs hid it).
name: ch4_sim6_crash_500_F50
description: "Fmod, F1 = 50 N into a 500 N/mm wall (thesis 4.3.1 simulation 6)"
duration: 10.5
controller: {type: fmod}
wall: {preset: stiff500, distance_mm: 20, direction: [0, 0, 1]}
safety_zone: {ctrldir: [0, 0, 1]}
sensors: {deadband_N: 0.05}
operator:
  F1: [{t: 0.1, force: [0, 0, 50]}, {t: 9.5, force: [0, 0, 0]}]
# As sims 1-3, for the nominal impact phase only (the sweep's first variant): the others differ
# by where in a control sample the impact falls, which the figures and results.csv compare.
video:
  - {name: video, variants: first}
  - {name: impact, camera: wall_side, slowmo: 10, window: impact, variants: first}
expect:
  # Impact at dvmax = 100 mm/s. No upper bound: the arm's rebound.
  max_tcp_speed_mm_s: {min: 95}
  # <= 1.1·k·dvmax·Ts·(1 + delay) = 440 N, >= Fmax (see ch4_sim5_crash_500_F15.yaml).
  peak_F2_N: {min: 20, max: 440}
  max_beta: {min: 0.99}
  # Physics, not the thesis: as in ch4_sim5_crash_500_F15.yaml, the 1,000 N/mm arm springs the tool
  # off this stiffer wall after the crash (2-6 losses in the first second), and with F1 = 50 N
  # pushing the thesis controller then chatters on the wall: 28-29 losses in the hold window at
  # every impact phase, each tap up to 10.7 N (measured), a limit cycle of about 0.3 s (beta
  # decays from 1 to 0.9 in 0.2 s, the robot creeps back, taps, backs off). The thesis's bounds
  # hold on its rigid model (ch4_sim6_crash_500_F50_rigid.yaml) at every phase, not on the physics
  # even with a far stiffer arm (README, "Convergence").
  hold_s: {min: 7.5}
  contact_losses_settling: {max: 6}
  contact_losses_holding: {max: 30}
  max_F2_holding_N: {max: 11}
sweep:
  # The impact phase: the wall moved over one control sample of travel (0.4 mm at 100 mm/s) in
  # 11 steps, so the impact falls at every point of a sample.
  wall.distance_mm: [20, 20.04, 20.08, 20.12, 20.16, 20.2, 20.24, 20.28, 20.32, 20.36, 20.4]
