# 1e308 N scaled by 10 overflows to inf: a non-finite input, not a solver failure.
# expect-exit: 1
# expect-message: non-finite input: the operator's force operator.F1 at t = 0.1000 s
name: force_inf
duration: 0.5
operator: {F1: [{t: 0.1, force: [1e308, 0, 0]}], F1_scale: 10}
