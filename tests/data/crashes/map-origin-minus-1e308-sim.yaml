# Configuration 1 of .
image: office1.pgm
resolution: 0.05
origin: [-1.2, -1e308, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
