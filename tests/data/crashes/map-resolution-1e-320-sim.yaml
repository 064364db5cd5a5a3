# Configuration 1 of section 4.2, reconstructed (see scenaros/office1.toml).
image: office1.pgm
resolution: 1e-320
origin: [-1.2, -0.6, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
