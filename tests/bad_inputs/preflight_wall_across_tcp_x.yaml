# A wall at distance 0 across TCP x meets the side of the 10 mm tip sphere: the tool started
# 10 mm inside a 500 N/mm wall (3.7 kN).
# expect-exit: 2
# expect-message: {file}:7:61: error: wall.distance_mm: the tool starts 10 mm inside the wall
name: wall_across_x
duration: 1
wall: {preset: stiff500, direction: [1, 0, 0], distance_mm: 0}
