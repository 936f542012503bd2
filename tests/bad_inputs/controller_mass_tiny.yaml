# Fmod mass 1e-300 gave +-1e300 mm/s commands and 422 mm out of the safety zone.
# expect-exit: 2
# expect-message: {file}:6:29: error: controller.params.mass: must be >= 1e-06
name: mass_tiny
duration: 1
controller: {params: {mass: 1e-300}}
