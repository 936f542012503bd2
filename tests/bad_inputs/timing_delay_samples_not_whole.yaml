# An integer key given a fraction.
# expect-exit: 2
# expect-message: {file}:6:25: error: timing.delay_samples: expected an integer (got 1.5)
name: delay_fraction
duration: 1
timing: {delay_samples: 1.5}
