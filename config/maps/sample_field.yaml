# Skypilot sample field: the paper's outdoor field, 10 x 10 cells of 2 m (20 m x 20 m).
# ROS map_server format: one PGM pixel per grid cell, image top row = north edge.
# Obstacles: two 2x2 blocks, one L, one bar, one small L in the south-west; 14 obstacle cells,
# every free cell 4-connected to every other. Load with skypilot.grid.load_map().
image: sample_field.pgm
mode: trinary
resolution: 2.0
origin: [0.0, 0.0, 0.0]   # ENU metres of the south-west corner of cell (0, 0); yaw must be 0
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
