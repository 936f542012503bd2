# Ts = physics_dt = 10 s was accepted.
# expect-exit: 2
# expect-message: {file}:7:14: error: timing.Ts: must be in [0.0001, 0.1] (got 10)
# expect-message: {file}:7:30: error: timing.physics_dt: must be in [1e-05, 0.1] (got 10)
name: Ts_10s
duration: 100
timing: {Ts: 10, physics_dt: 10}
