# An 8 x 6 map at 0.5 m: a wall all round, a pillar at cell (3, 2), an unknown 2 x 2 corner.
image: house.pgm
resolution: 0.5
origin: [-1.0, -1.0, 0.0]
negate: 1
mode: scale
occupied_thresh: 0.65
free_thresh: 0.196
