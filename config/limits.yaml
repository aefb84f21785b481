# Size limits of everything that enters the core (CLI, planners, localizer): bigger maps are
# refused with a clear error instead of running out of memory. The nodes take the same keys as
# ROS parameters (skypilot_planner/config/planner.yaml, skypilot_localization/config/...).
# $SKYPILOT_LIMITS names another file of this form.
limits:
  max_cells_per_side: 1024   # cells along either side of a map
  max_cells: 262144          # cells in all (512 x 512)
  min_resolution_m: 0.01     # cell side, metres
  max_resolution_m: 100.0
  max_memory_mb: 1024        # biggest array one step may build: the planners' all-pairs closure
                             # (21 bytes x free cells^2: about 7,000 free cells) or the
                             # localizer's distance field
