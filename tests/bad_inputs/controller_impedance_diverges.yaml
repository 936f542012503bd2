# Ts·damping/mass = 0.004 · 10 / 0.01 = 4: the discrete impedance's velocity update diverges.
# expect-exit: 2
# expect-message: {file}:6:59: error: controller.params.mass: must be > Ts·damping/2 = 0.02
name: impedance_diverges
duration: 1
controller: {type: impedance, params: {damping: 10, mass: 0.01}}
