rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    skypilot.config: '{"format": 1, "map": {"height": 10, "origin": [0.0, 0.0], "resolution":
      2.0, "rows": ["..........", "..........", "..##......", "..##...#..", ".......#..",
      ".....###..", "..........", ".#........", ".##....##.", ".........."], "width":
      10, "yaml": "config/maps/sample_field.yaml"}, "mission": {"autopilot": "", "instruction":
      "cover the whole field, never enter the no-fly zone at (6, 1)", "link_mode":
      "offboard", "model_dir": "", "no_fly": [], "planner": "mission", "search_nodes":
      40000, "speed_m_s": 2.0, "start": [0, 0], "time_scale": 2.0, "vision": false,
      "vision_mode": "off"}, "nodes": {"coverage_mapper": {"allow_clearing_prior":
      false, "clear_free_fraction": 0.8, "frame_id": "map", "free_thresh": 0.35, "hit_splat":
      false, "hysteresis_m": 0.2, "map_yaml": "config/maps/sample_field.yaml", "max_cells":
      262144, "max_cells_per_side": 1024, "max_memory_mb": 1024.0, "max_pose_outside_m":
      10.0, "max_scan_pose_skew_s": 0.005, "min_occupied_pixels": 3, "no_return_clears":
      true, "occupancy_publish_period_s": 1.0, "occupancy_resolution_m": 0.25, "occupied_thresh":
      0.65, "p_hit": 0.7, "p_max": 0.97, "p_min": 0.12, "p_miss": 0.4, "pose_sources":
      ["radar_localizer"], "publish_period_s": 1.0, "scan_sources": ["*radar*"], "scan_topic":
      "scan", "source_policy": "ignore", "start_type_description_service": true, "vehicle_pose_sources":
      ["mavlink_bridge"], "vehicle_pose_topic": ""}, "mavlink_bridge": {"acceptance_radius_m":
      0.3, "altitude_m": 0.8, "arm_timeout_s": 60.0, "auto_start": false, "autostart":
      true, "breach_margin_m": 1.0, "command_retries": 3, "command_timeout_s": 1.5,
      "compid": 191, "configure_timeout_s": 10.0, "field_height": 10, "field_width":
      10, "frame_id": "map", "gcs_heartbeat": false, "grid_origin_x": 0.0, "grid_origin_y":
      0.0, "heartbeat_hz": 1.0, "height_policy": "refuse", "hold_s": 0.0, "land_after_breach_s":
      5.0, "land_settle_s": 8.0, "link_mode": "offboard", "link_timeout_s": 3.0, "lock_telemetry_messages":
      3, "lock_window_s": 2.0, "max_altitude_m": 3.0, "max_plan_cells": 500, "max_plan_points":
      2000, "max_speed_m_s": 4.0, "min_altitude_m": 0.5, "mission_initial_timeout_s":
      1.5, "mission_item_timeout_s": 0.25, "mission_leg_margin_m": 0.1, "mission_nudge_s":
      3.0, "mission_retries": 5, "offboard_brake_m_s2": 2.0, "offboard_edge_clearance_m":
      0.65, "offboard_edge_inset_m": 0.5, "offboard_feedforward": true, "offboard_ramp_s":
      0.5, "offboard_rate_hz": 20.0, "offboard_stop_clearance_m": 0.3, "offboard_stop_decel_m_s2":
      0.8, "offboard_stop_reaction_s": 0.0, "offboard_warmup_s": 1.5, "on_deactivate":
      "land", "origin_lat": 47.397742, "origin_lon": 8.545594, "param_check": "warn",
      "path_plan_sources": ["planner"], "plan_input": "path_plan", "plan_margin_m":
      0.5, "pose_rate_hz": 20.0, "progress_landed_s": 1.0, "progress_min_m": 0.25,
      "progress_timeout_s": 8.0, "reconnect_interval_s": 1.0, "replan_retry_s": 1.0,
      "replan_service": "plan", "resolution": 2.0, "safe_altitude_m": 2.5, "settle_radius_m":
      0.6, "signing_key_file": "", "source_policy": "ignore", "stall_action": "land",
      "start_type_description_service": true, "state_rate_hz": 10.0, "sysid": 1, "target_system":
      0, "turn_radius_m": 0.8, "url": "udpout:127.0.0.1:41345", "verify_upload": true,
      "vision": "off", "vision_carry_forward": true, "vision_max_age_s": 0.5, "vision_max_sigma_m":
      0.3, "vision_origin_alt_m": 0.0, "vision_topic": "pose", "vision_yaw": false,
      "vision_yaw_sigma_deg": 1.0, "watchdog_s": 3.0, "waypoint_sources": ["planner"]},
      "planner": {"altitude_m": 0.8, "background_planning": "auto", "c1": 1.0, "c2":
      0.0, "c3": 1.0, "coverage_map_sources": ["coverage_mapper"], "dr_budget": -1.0,
      "edge_margin_m": 0.5, "frame_id": "map", "horizon": 0, "hysteresis_m": 0.2,
      "instruction": "", "instruction_min_interval_s": 0.1, "instruction_parser":
      "rules", "llm_api_key_env": "OPENAI_API_KEY", "llm_backend": "openai", "llm_base_url":
      "http://127.0.0.1:8000/v1", "llm_cache_dir": "", "llm_device": "", "llm_extra_body":
      "", "llm_max_tokens": 512, "llm_model": "", "llm_retries": 1, "llm_samples":
      8, "llm_timeout_s": 20.0, "max_cells": 262144, "max_cells_per_side": 1024, "max_memory_mb":
      1024.0, "model_dir": "", "no_fly_cells": [-1, -1], "operator_nodes": ["demo_operator",
      "/rviz2", "/rviz", "/regress_player", "/bag_play", "live_view"], "planner":
      "mission", "pose_sources": ["radar_localizer"], "replan_on_cell_change": true,
      "replan_when_on_course": false, "search_nodes": 40000, "search_threads": 0,
      "source_policy": "ignore", "start_type_description_service": true}, "radar_localizer":
      {"altitude_m": 0.8, "attitude_sources": ["mavlink_bridge"], "coverage_map_sources":
      ["coverage_mapper"], "frame_id": "map", "initial_pose_margin_m": 1.0, "initial_x":
      1.0, "initial_y": 1.0, "map_update_topic": "coverage_map", "max_attitude_skew_s":
      0.15, "max_cells": 262144, "max_cells_per_side": 1024, "max_jump_m": 1.5, "max_memory_mb":
      1024.0, "max_rmse_m": 0.25, "max_sigma_m": 0.3, "max_speed_m_s": 4.0, "max_unmapped_ratio":
      0.6, "min_beams": 8, "min_inlier_ratio": 0.8, "occupied_thresh": 65, "operator_nodes":
      ["demo_operator", "/rviz2", "/rviz", "/regress_player", "/bag_play", "live_view"],
      "prior_history_s": 2.0, "prior_topic": "vehicle_pose", "scan_queue_depth": 5,
      "scan_sources": ["*radar*"], "search_radius_m": 0.5, "source_policy": "ignore",
      "start_type_description_service": true, "unmapped_m": 0.5, "vehicle_pose_sources":
      ["mavlink_bridge"], "yaw_search_deg": 0.0}, "radar_sim": {"beams": 72, "dropout":
      0.02, "map_yaml": "config/maps/sample_field.yaml", "max_cells": 262144, "max_cells_per_side":
      1024, "max_memory_mb": 1024.0, "noise_std_m": 0.02, "pose_topic": "vehicle_pose",
      "range_max": 20.0, "rate_hz": 20.0, "seed": 0, "start_type_description_service":
      true, "truth_map_yaml": "", "unmapped_cells": [-1, -1]}}, "topics": {"/diagnostics":
      "diagnostic_msgs/msg/DiagnosticArray", "/initialpose": "geometry_msgs/msg/PoseWithCovarianceStamped",
      "/skypilot/attitude": "geometry_msgs/msg/QuaternionStamped", "/skypilot/coverage_grid":
      "nav_msgs/msg/OccupancyGrid", "/skypilot/coverage_map": "skypilot_msgs/msg/CoverageMap",
      "/skypilot/instruction": "std_msgs/msg/String", "/skypilot/map": "nav_msgs/msg/OccupancyGrid",
      "/skypilot/mission_spec": "std_msgs/msg/String", "/skypilot/occupancy": "nav_msgs/msg/OccupancyGrid",
      "/skypilot/path": "nav_msgs/msg/Path", "/skypilot/path_plan": "skypilot_msgs/msg/PathPlan",
      "/skypilot/pose": "geometry_msgs/msg/PoseWithCovarianceStamped", "/skypilot/scan":
      "sensor_msgs/msg/LaserScan", "/skypilot/vehicle_pose": "geometry_msgs/msg/PoseStamped",
      "/skypilot/vehicle_state": "skypilot_msgs/msg/VehicleState", "/skypilot/waypoint":
      "geometry_msgs/msg/PointStamped"}}'
  duration:
    nanoseconds: 11973709391
  files:
  - duration:
      nanoseconds: 11973709391
    message_count: 922
    path: demo_mission.mcap
    starting_time:
      nanoseconds_since_epoch: 1798135511844472386
  message_count: 922
  relative_file_paths:
  - demo_mission.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1798135511844472386
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 62
    topic_metadata:
      name: /diagnostics
      offered_qos_profiles: []
      serialization_format: cdr
      type: diagnostic_msgs/msg/DiagnosticArray
      type_description_hash: 
        RIHS01_5a8a36efb05fb25070fa0fb3810290c0e6cd4862b54a8fb975a1ee8dc55a333e
  - message_count: 193
    topic_metadata:
      name: /skypilot/attitude
      offered_qos_profiles: []
      serialization_format: cdr
      type: geometry_msgs/msg/QuaternionStamped
      type_description_hash: 
        RIHS01_381add86c6c3160644d228ca342182c7fd6c7fab11c7a85ad817a9cc22dbac6e
  - message_count: 2
    topic_metadata:
      name: /skypilot/path_plan
      offered_qos_profiles: []
      serialization_format: cdr
      type: skypilot_msgs/msg/PathPlan
      type_description_hash: 
        RIHS01_49b2acf054d30e79dfc1773ad8f8a4c7894c0507500b85b0959ae8c117716969
  - message_count: 13
    topic_metadata:
      name: /skypilot/coverage_grid
      offered_qos_profiles: []
      serialization_format: cdr
      type: nav_msgs/msg/OccupancyGrid
      type_description_hash: 
        RIHS01_8d348150c12913a31ee0ec170fbf25089e4745d17035792a1ba94d6f0bc0cfc7
  - message_count: 13
    topic_metadata:
      name: /skypilot/coverage_map
      offered_qos_profiles: []
      serialization_format: cdr
      type: skypilot_msgs/msg/CoverageMap
      type_description_hash: 
        RIHS01_79a367551d844805bfa7b914dc78e2c2de5e6fc35747f4839fbc4fcf84039df3
  - message_count: 1
    topic_metadata:
      name: /skypilot/instruction
      offered_qos_profiles: []
      serialization_format: cdr
      type: std_msgs/msg/String
      type_description_hash: 
        RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18
  - message_count: 1
    topic_metadata:
      name: /skypilot/map
      offered_qos_profiles: []
      serialization_format: cdr
      type: nav_msgs/msg/OccupancyGrid
      type_description_hash: 
        RIHS01_8d348150c12913a31ee0ec170fbf25089e4745d17035792a1ba94d6f0bc0cfc7
  - message_count: 1
    topic_metadata:
      name: /skypilot/mission_spec
      offered_qos_profiles: []
      serialization_format: cdr
      type: std_msgs/msg/String
      type_description_hash: 
        RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18
  - message_count: 12
    topic_metadata:
      name: /skypilot/occupancy
      offered_qos_profiles: []
      serialization_format: cdr
      type: nav_msgs/msg/OccupancyGrid
      type_description_hash: 
        RIHS01_8d348150c12913a31ee0ec170fbf25089e4745d17035792a1ba94d6f0bc0cfc7
  - message_count: 1
    topic_metadata:
      name: /skypilot/path
      offered_qos_profiles: []
      serialization_format: cdr
      type: nav_msgs/msg/Path
      type_description_hash: 
        RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b
  - message_count: 153
    topic_metadata:
      name: /skypilot/pose
      offered_qos_profiles: []
      serialization_format: cdr
      type: geometry_msgs/msg/PoseWithCovarianceStamped
      type_description_hash: 
        RIHS01_26432f9803e43727d3c8f668d1fdb3c630f548af631e2f4e31382371bfea3b6e
  - message_count: 153
    topic_metadata:
      name: /skypilot/scan
      offered_qos_profiles: []
      serialization_format: cdr
      type: sensor_msgs/msg/LaserScan
      type_description_hash: 
        RIHS01_64c191398013af96509d518dac71d5164f9382553fce5c1f8cca5be7924bd828
  - message_count: 184
    topic_metadata:
      name: /skypilot/vehicle_pose
      offered_qos_profiles: []
      serialization_format: cdr
      type: geometry_msgs/msg/PoseStamped
      type_description_hash: 
        RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8
  - message_count: 120
    topic_metadata:
      name: /skypilot/vehicle_state
      offered_qos_profiles: []
      serialization_format: cdr
      type: skypilot_msgs/msg/VehicleState
      type_description_hash: 
        RIHS01_a05cd6d2d1569a182eeb84caf6a470d837b8c19a4531616b9d5c247966bdc234
  - message_count: 13
    topic_metadata:
      name: /skypilot/waypoint
      offered_qos_profiles: []
      serialization_format: cdr
      type: geometry_msgs/msg/PointStamped
      type_description_hash: 
        RIHS01_4c0296af86e01e562e9e0405d138a01537247580076c58ea38d7923ac1045897
  version: 9
