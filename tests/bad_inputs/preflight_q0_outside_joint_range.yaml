# A start pose outside the joint ranges read 4 kN on F2 at t = 0 and reported ok.
# Joint 2 of scenes/irb140.xml ranges over [-90, 110] deg.
# expect-exit: 2
# expect-message: {file}:7:21: error: robot.q0_deg[1]: joint 2 starts at 120 deg, outside its range [-90, 110] deg
name: q0_outside
duration: 1
robot: {q0_deg: [0, 120, 10, 0, 60, 0]}
