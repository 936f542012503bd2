# 1e-12 s overflowed the physics step count to zero: a frozen robot reported ok.
# expect-exit: 2
# expect-message: {file}:6:22: error: timing.physics_dt: must be in [1e-05, 0.1] (got 1e-12)
name: physics_dt_tiny
duration: 1
timing: {physics_dt: 1e-12}
