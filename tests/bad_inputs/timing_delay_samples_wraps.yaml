# 4294967297 wrapped to 1 in a 32-bit int: a log byte-identical to delay 1.
# expect-exit: 2
# expect-message: {file}:6:25: error: timing.delay_samples: must be <= 250 (got 4294967297)
name: delay_wraps
duration: 1
timing: {delay_samples: 4294967297}
