# The coverage map M_t: obstacles and how often each cell was visited.
# Cells are row-major from the south-west corner: index = y * width + x (as nav_msgs/OccupancyGrid).
std_msgs/Header header
uint32 width
uint32 height
float32 resolution              # metres per cell
geometry_msgs/Pose origin       # pose of the south-west corner of cell (0, 0) in header.frame_id
bool[] obstacles                # width * height, true = not traversable
uint16[] visit_counts           # width * height, times the vehicle entered each cell
Cell current_cell               # where the vehicle is now
bool has_current_cell           # false until a pose has been received
float32 coverage_rate           # CR so far: visited free cells / free cells, in [0, 1]
float32 duplicate_rate          # DR so far: cells visited more than once / visited cells, in [0, 1]
uint32 trajectory_length        # cells flown so far, the start cell included
