# A wall behind the tool (travel along -z_tcp, surface at the TCP) holds the whole tip sphere:
# 20 mm inside (9.3 kN).
# expect-exit: 2
# expect-message: {file}:7:62: error: wall.distance_mm: the tool starts 20 mm inside the wall
name: wall_behind
duration: 1
wall: {preset: stiff500, direction: [0, 0, -1], distance_mm: 0}
