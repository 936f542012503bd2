# Fmod dvmax 1e300: the clamp no longer bounds anything.
# expect-exit: 2
# expect-message: {file}:6:30: error: controller.params.dvmax: must be in [0, 2500]
name: dvmax_huge
duration: 1
controller: {params: {dvmax: 1e300}}
