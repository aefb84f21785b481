# Parameters of radar_sim (simulation only: ray-cast scans where there is no radar):
# ros2 run skypilot_localization radar_sim --ros-args --params-file radar_sim.yaml
radar_sim:
  ros__parameters:
    map_yaml: ""             # map_server YAML of the field; "" = subscribe to map
    rate_hz: 10.0            # scans per second
    beams: 72                # beams of one scan (the paper's N)
    range_max: 20.0          # longest return, metres
    noise_std_m: 0.02        # range noise (standard deviation)
    dropout: 0.02            # share of beams returned as NaN
    seed: 0                  # noise seed: the same flight gives the same scans
    truth_map_yaml: ""       # the world as it is; "" = the prior map
    unmapped_cells: [-1, -1] # obstacles the prior map does not know (flat x, y pairs); [-1, -1] = none
    pose_topic: vehicle_pose # PoseStamped the scans are cast from (sim_truth_pose: SIH's truth, sih_truth)
    max_cells_per_side: 1024 # biggest map accepted (cells per side) ...
    max_cells: 262144        # ... (cells in all) ...
    max_memory_mb: 1024.0    # ... and memory
