# Parameters of radar_localizer: ros2 run skypilot_localization radar_localizer --ros-args --params-file radar_localizer.yaml
# Every key is the node's default (test/ros/test_parameters_docs.py checks it), all read-only once the
# node runs; meanings and ranges: docs/parameters.md.
radar_localizer:
  ros__parameters:
    frame_id: map
    initial_x: .nan          # metres ENU; NaN = wait for /initialpose
    initial_y: .nan
    occupied_thresh: 65      # OccupancyGrid values >= this (or -1) are obstacles
    search_radius_m: 0.5     # correlative pre-search around the prior before least squares
    max_rmse_m: 0.25         # reject fixes that fit the map worse than this
    min_beams: 8             # fewer valid returns: no fix
    min_inlier_ratio: 0.8    # share of the returns that must land on the map
    prior_topic: ""          # "" = seed from the last fix; vehicle_pose = from the autopilot's estimate at the scan's stamp
    prior_history_s: 2.0     # autopilot estimates kept for scans that waited in the queue
    prior_after_gap_s: 0.0   # with prior_topic: 0 = its estimate seeds every scan; > 0 = only a scan this long after the last fix
                             # a gap (this, or 0.5 s) probes its first fix for aliases, with or without prior_topic: weighed by the estimate, else by the last fix at max_speed_m_s (an alias it cannot rule out: not published)
    altitude_m: 0.8          # z of the published pose (the field is planar)
    max_attitude_skew_s: 0.15 # use the attitude stamped nearest the scan; none this close: reject
    max_jump_m: 1.5          # reject fixes farther than this from the autopilot's estimate (radar only: + max_speed_m_s x elapsed from the last fix)
    max_speed_m_s: 5.0       # top speed: the prior is predicted at constant velocity, bounded by it
    unmapped_m: 0.5          # a return this far inside the map's free space hit something unmapped: left out of the fit
    max_unmapped_ratio: 0.6  # more unmapped returns than this share of the scan: no fix
    map_update_topic: coverage_map          # obstacles radar perception adds are merged into the SDF; "" = prior map only
    yaw_search_deg: 0.0      # fit headings within this of the autopilot's yaw, keep the best; 0 = its yaw as it is
    scan_queue_depth: 5      # scans kept waiting for the localizer; 1 = only the newest
    max_sigma_m: 0.3         # a fix whose covariance's largest sigma exceeds this is not published (untrusted_fixes); 0 = all
    initial_pose_margin_m: 1.0 # an /initialpose farther than this off the map is refused (counted on /diagnostics)
    max_cells_per_side: 1024 # biggest map accepted (cells per side) ...
    max_cells: 262144        # ... (cells in all) ...
    max_memory_mb: 1024.0    # ... and memory of its distance field (~48 B a pixel of about 0.1 m, 4 m margin)
    # who may publish each input (docs/deployment.md): a second publisher is an ERROR on /diagnostics
    source_policy: ignore    # ignore: drop what does not continue the source's stream; merge: take all; strict: also refuse a sole stranger
    scan_sources: ["*radar*"]  # fnmatch patterns of node names, relative = this namespace; "*" = any
    attitude_sources: [mavlink_bridge]
    vehicle_pose_sources: [mavlink_bridge]
    coverage_map_sources: [coverage_mapper]
    operator_nodes: [demo_operator, /rviz2, /rviz, /regress_player, /bag_play, live_view]  # /initialpose only from these
