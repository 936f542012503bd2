# sweep_crash_stiffness_speed.yaml cut to 0.3 s and 12 variants for tests/cluster/slurm_test.sh.
# The expect bound fails for one variant (10 N/mm at F1 = 10 N, 2.5 mm deep), so the test also
# sees a shard that runs to the end with a run that is not ok.
name: slurm_sweep
description: Fmod into a wall of 10..500 N/mm at 10, 50, 100 mm/s, 0.3 s
duration: 0.3
wall: {stiffness_N_per_mm: 500, distance_mm: 5, direction: [0, 0, 1]}
controller: {type: fmod}
safety_zone: {ctrldir: [0, 0, 1]}
sensors: {deadband_N: 0.05}
operator:
  F1: [{t: 0.02, force: [0, 0, 1]}]
sweep:
  wall.stiffness_N_per_mm: [10, 100, 250, 500]
  operator.F1_scale: [1, 5, 10]
expect:
  max_penetration_mm: {max: 2}
