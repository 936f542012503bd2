# Issue 15, item 1: rotational lead-through, twisting the tool into a wall's edge. A 500 N/mm
# wall across TCP x, 11 mm from the TCP: the side of the 10 mm tip sphere is 1 mm from it. The
# operator twists with T1 = −600 N·mm about TCP y, which swings the sphere's centre (10 mm behind
# the TCP on the tool axis) towards +x at r·w = 10 mm · 0.6 rad/s = 6 mm/s (steady rate
# T1 / D = 0.6 rad/s). The sphere meets the wall at the lever r = 10 mm from the TCP, so the
# contact force F gives F2's torque about the TCP T2y = +r·F, against T1, and the contact's
# rotational stiffness is k·r² = 500 · 10² = 50,000 N·mm/rad. Only TCP y is controlled
# translationally: x and z are held, so only the rotation can give way (the forces' Fmod is not
# what protects the tool here). The rotational controller at its defaults (Fmod at a 100 mm lever:
# Tmax = 2000 N·mm, T2lim2 = 800 N·mm).
name: beyond_rot_twist_wall_edge
description: "twisting the tool with 600 N·mm into a 500 N/mm wall's edge (issue 15: rotational lead-through)"
duration: 2.5
controller: {type: fmod, rotational: {}}
wall: {preset: stiff500, distance_mm: 11, direction: [1, 0, 0]}
safety_zone: {ctrldir: [0, 1, 0]}
sensors: {deadband_N: 0.05, torque_deadband_Nmm: 5}
operator:
  F1: [{t: 0.1, torque_Nmm: [0, -600, 0]}, {t: 2.0, torque_Nmm: [0, 0, 0]}]
expect:
  # T1 and T2 oppose: beta rises by |T2| / (L · nbrsamples) per sample, to 1 (and |T2| >= Tmax
  # sets it at once): control passes to F2's torque.
  max_betarot: {min: 0.99}
  # The wall's torque on the tool: at most Tmax, where the exceptions set beta = 1 and stop the
  # turn, plus what the sample in which Tmax is crossed and the delay sample add at the approach
  # rate: Tmax + 1.1 · k·r² · w · Ts · (1 + delay) = 2000 + 1.1 · 50,000 · 0.6 · 0.004 · 2
  # = 2264 N·mm (10 % for the rate's overshoot, as the forces' bound;
  # tests/tools/harness/rotation_claims_test.cc checks it at every sample in contact). T2 also
  # reads the tool's own inertia when Fmod brakes the turn as the tool leaves the wall (stoprate:
  # w falls by 1 − 0.25 of it in a sample): I·(1 − stoprate)·dwmax / Ts, with the tool's
  # I = 0.4 kg·(140 mm)² + 0.5 kg·(70 mm)² + the shaft's own 0.5 kg·(120 mm)²/12 = 0.0109 kg·m²
  # about the TCP, is 2040 N·mm, twice that for the arm's ringing as it stops: a load applied as a
  # step peaks at 1 + exp(−ζπ/√(1 − ζ²)) times its static response, 1.73 at the elastic arm's
  # damping ratio ζ = 0.1 (scenes/irb140.xml) and at most 2 (undamped), the bound taken here; the
  # forces' elastic overshoot in ch4_sim2 is the same effect: peak T2 <= 2264 + 4080 = 6344 N·mm.
  peak_T2_Nmm: {max: 6344}
sweep:
  # The impact phase: the wall moved over one control sample of the sphere's travel
  # (6 mm/s · 4 ms = 0.024 mm) in 5 steps.
  wall.distance_mm: [11, 11.006, 11.012, 11.018, 11.024]
