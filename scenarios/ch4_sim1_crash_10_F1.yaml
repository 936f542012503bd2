# Thesis 4.3.1, simulation 1 (Fig 4.6; Appendix C.4 "Simulation 1"): F1 = 1 N drives the tool into a
# 10 N/mm wall. The thesis: beta becomes one and control passes to F2; the velocity reverses to
# reduce F2 to a low value; the robot then stops because F1 still pushes.
# Settings the thesis gives: Fmod with its own parameters (controller defaults: Fmax 20 N,
# m 0.01 N·s²/mm, d 0.1 N·s/mm, dvmax 100 mm/s), Ts 4 ms, wall stiffness, F1.
# Choices it does not give:
# - The wall lies along TCP +z, the tool axis (straight down at the default pose). The TCP is the
#   tool's outermost point along z, so contact starts after exactly distance_mm of travel.
# - 5 mm to the wall: F1/d = 10 mm/s is reached with time constant m/d = 0.1 s, so the tool meets
#   the wall at steady speed (about 0.6 s after the push).
# - Only the crash direction is controlled (ctrldir [0, 0, 1]), as in the thesis's one-axis wall
#   model: F2 also reads the wall's friction sideways, which would otherwise drive the other axes.
# - sensors.deadband_N 0.05: off the wall the physics leaves a ~1e-6 N residual on F2; the thesis's
#   rules test F2 == 0 exactly, so the residual would hold beta at 1 for ever. 0.05 N is far below
#   every force in the run.
# - A long push: F2 stays below Fmax here, so no exception sets beta; it grows only by |F2|/nbrsamples per
#   sample while the contact force is small, and reaches 1 after about 6 s.
# The operator pushes for 9.4 s (from 0.1 s, at least 8 s after the impact) and lets go at 9.5 s:
# long enough to see chattering (issue: the first round's 1.5 s runs hid it).
name: ch4_sim1_crash_10_F1
description: "Fmod, F1 = 1 N into a 10 N/mm wall (thesis 4.3.1 simulation 1)"
duration: 10.5
controller: {type: fmod}
wall: {preset: soft10, distance_mm: 5, direction: [0, 0, 1]}
safety_zone: {ctrldir: [0, 0, 1]}
sensors: {deadband_N: 0.05}
operator:
  F1: [{t: 0.1, force: [0, 0, 1]}, {t: 9.5, force: [0, 0, 0]}]
# The overview of the whole run, and the impact close up: 10x slow motion along the wall's surface
# over the peak F2 +- 0.1 s.
video:
  - {name: video}
  - {name: impact, camera: wall_side, slowmo: 10, window: impact}
expect:
  # Steady speed F1/d = 10 mm/s before the wall; a first-order approach does not overshoot (2 %).
  max_tcp_speed_mm_s: {min: 9.8, max: 10.2}
  # The merged force turns once F2 outweighs F1 (about 1 N, 0.1 mm in); the impedance then coasts at
  # most v·m/d = 1 mm, plus the sample and the delay sample at 10 mm/s (0.08 mm):
  # k·(0.1 + 1 + 0.08) mm = 11.8 N.
  peak_F2_N: {min: 1, max: 12}
  # "beta becomes one" and stays there while F1 and F2 oppose.
  max_beta: {min: 0.99}
  # The thesis (4.3.1, 5): "the robot will stay in contact with the object until it is moved away
  # from it". From 1 s after the first contact until the operator lets go (the hold window, at
  # least 7.5 s here): no contact loss, and F2 light but present, between the 0.05 N deadband and
  # F2lim2 = 8 N, below which Fmod brakes a falling F2. Before that at most two losses (the
  # thesis's rigid model, measured at every impact phase: two in sim 1, at most one elsewhere).
  hold_s: {min: 7.5}
  contact_losses_holding: {max: 0}
  min_F2_holding_N: {min: 0.05}
  max_F2_holding_N: {max: 8}
  contact_losses_settling: {max: 2}
