# Ts 1e-300 s gave zero samples, no log and status ok.
# expect-exit: 2
# expect-message: {file}:6:14: error: timing.Ts: must be in [0.0001, 0.1] (got 1e-300)
name: Ts_tiny
duration: 1
timing: {Ts: 1e-300}
