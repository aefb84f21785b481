# mavlink_bridge parameters (each declared once in skypilot_bridge/bridge_params.py, whose
# defaults come from the core dataclasses; test_bridge_node checks this file against them).
# Defaults match PX4 SITL on this machine; the field comes from the map topic. Timeouts follow
# the MAVLink mission protocol. Only max_speed_m_s may change in flight (ros2 param set).
mavlink_bridge:
  ros__parameters:
    # lifecycle: configure (open + check the link) and activate at start, as Nav2's autostart
    autostart: true
    configure_timeout_s: 10.0   # HEARTBEAT locked, HOME_POSITION, PX4 parameter check
    # link: PX4 SITL sends its onboard stream to 14540; on a Jetson use serial:/dev/ttyTHS1:921600
    url: "udpin:0.0.0.0:14540"
    sysid: 1                  # a companion shares the vehicle's system id
    compid: 191               # MAV_COMP_ID_ONBOARD_COMPUTER
    # lock-on: the autopilot is the first sender (one address + sysid/compid) whose HEARTBEAT
    # comes with streamed telemetry (ATTITUDE, LOCAL_POSITION_NED, SYS_STATUS, ...): a lone
    # spoofed HEARTBEAT never wins. Then only its datagrams are read (the rest are counted on
    # /diagnostics as rx_other_address / rx_foreign) and only it gets ours.
    target_system: 0          # 0 = any sysid passing the rule; set it (e.g. 1) to allow only that one
    lock_telemetry_messages: 3  # telemetry frames needed with the HEARTBEAT ...
    lock_window_s: 2.0          # ... within this window
    heartbeat_hz: 1.0
    link_timeout_s: 3.0       # no message for this long = link lost (plan paused)
    reconnect_interval_s: 1.0
    signing_key_file: ""      # MAVLink 2 signing key (64 hex digits or a passphrase)
    gcs_heartbeat: false      # true: also a GCS heartbeat, PX4 sends texts but takes us for its GCS
    # how plans are flown: "mission" (upload, AUTO.MISSION) or "offboard" (setpoints per cell)
    link_mode: "mission"
    plan_input: "path_plan"   # "path_plan" (whole plans) or "waypoint" (one goal at a time); never both
    # the field: the map topic's (OccupancyGrid on map, latched). A positive field_width /
    # field_height (with resolution and grid_origin_*) overrides it and is checked against the
    # map: a mismatch is an ERROR on /diagnostics and refuses plans.
    field_width: 0            # 0 = the map's
    field_height: 0
    resolution: 2.0           # metres per cell (override only)
    grid_origin_x: 0.0        # ENU metres of cell (0,0)'s south-west corner (override only)
    grid_origin_y: 0.0
    origin_lat: .nan          # geodetic ENU origin; NaN = PX4's HOME_POSITION
    origin_lon: .nan
    altitude_m: 0.8           # above home
    acceptance_radius_m: 0.3  # at most half a cell (PX4's NAV_ACC_RAD default of 10 m is useless here)
    settle_radius_m: 0.6      # offboard: or within this, hovering, with the setpoint on the target
    turn_radius_m: 0.8        # offboard: at a turn, the next run starts this close to the corner
    mission_nudge_s: 3.0      # mission mode: an item PX4 stays short of this long is moved on; 0 = off
    mission_leg_margin_m: 0.1  # mission mode: this far off its leg's cells: hold, then on; 0 = off
    mission_straight_legs: true  # mission mode: one item per straight run (PX4 plans its speed over it)
    mission_takeoff: offboard  # mission mode: take off in OFFBOARD, then AUTO.MISSION; auto: AUTO.TAKEOFF
    mission_turn_acceptance_m: 0.8  # mission mode: the acceptance radius at right-angle turns; 0 = acceptance_radius_m
    start_cell: ""            # X,Y where the vehicle stands at the start ('' = unknown)
    start_fix_max_offset_m: 0.5  # before arming: the position this near the start cell's centre (and pose ~ estimate)
    start_fix_hold_s: 2.0     # ... for this long, else the arm is refused; 0 = off
    hold_s: 0.0
    # safety, enforced whatever the planner sends
    plan_margin_m: 0.5        # planned points at least this far inside the field
    breach_margin_m: 1.0      # flying this far outside = breach: hold at once
    land_after_breach_s: 5.0  # ... and land if it lasts
    min_altitude_m: 0.5
    max_altitude_m: 3.0
    max_speed_m_s: 1.0        # runtime-changeable (on-set callback; (0, 100] m/s)
    max_plan_cells: 500
    max_plan_points: 2000     # PathPlan.waypoints (sub-cell sweeps) may be denser than cells
    # protocol timing
    mission_initial_timeout_s: 1.5
    mission_item_timeout_s: 0.25
    mission_retries: 5
    command_timeout_s: 1.5
    command_retries: 3
    offboard_rate_hz: 20.0
    offboard_warmup_s: 1.5    # stream this long before asking for OFFBOARD
    verify_upload: true       # read the mission back and compare
    param_check: "warn"       # COM_OF_LOSS_T, COM_OBL_RC_ACT, NAV_DLL_ACT, GF_ACTION: warn | refuse | off
    auto_start: false         # fly a new plan at once if armed (else wait for ~/start)
    offboard_ramp_s: 0.5      # the setpoint's walk: stop to full speed (and back) over this long
    offboard_brake_m_s2: 2.0  # the walk slows down at most this hard (turns, the end)
    offboard_stop_decel_m_s2: 0.8  # toward a stop: speed <= sqrt(2 a (d + room in its cell - clearance))
    offboard_stop_clearance_m: 0.3 # a: PX4's real deceleration (SIH truth); clearance: its estimate error
    offboard_edge_clearance_m: 0.65  # [0, 1] where an overshoot leaves the plan's cells: 0.5 m + (0.5 m/s)^2/(2 a); 0: off
    offboard_stop_reaction_s: 0.0  # [0, 5] there PX4's vehicle goes on this long before braking (SIH truth 0.68 s); 0: off
    offboard_edge_inset_m: 0.5  # [0, 1] there the walk stops this short of the stop, inside its cell; 0: off
    land_settle_s: 8.0        # [0, 120] a land in flight: stop in a plan cell, wait this long at most to be still; 0: at once
    offboard_feedforward: true  # velocity feed-forward with the position setpoint
    # the progress watchdog: no progress for progress_timeout_s, or on the ground while flying
    progress_timeout_s: 8.0
    progress_min_m: 0.25
    progress_landed_s: 1.0
    stall_action: "land"      # after the hold: hold | replan | rtl | land
    vision_lost_action: "land"  # airborne on vision, no pose sent for 2 s: land | off
    # below safe_altitude_m without a range finder as PX4's height reference (EKF2_HGT_REF 2)
    height_policy: "refuse"   # refuse | raise | off
    safe_altitude_m: 2.5
    arm_timeout_s: 60.0       # wait this long for PX4 to allow arming (estimator start-up)
    on_deactivate: "land"     # deactivate / shutdown in the air: land | hold
    watchdog_s: 3.0           # our HEARTBEAT stops if the node's executor has not run this long
    # an offboard plan that does not start at or next to the vehicle's cell is refused and the
    # vehicle holds at that cell's centre: ask the planner (PlanPath) for a new plan; "" = don't
    replan_service: "plan"
    replan_retry_s: 1.0       # at most one request this often while the refusal stands
    # the localizer's pose to PX4 as external vision (ODOMETRY; docs/px4_vision.md): off | auto
    # (when PX4's EKF2_EV_CTRL fuses horizontal position) | on; needs origin_lat / origin_lon
    vision: "off"
    vision_topic: "pose"      # PoseWithCovarianceStamped in field ENU (the radar localizer's)
    vision_max_age_s: 1.0     # [0.01, 10] an older pose is not sent (WARN on /diagnostics)
    vision_max_sigma_m: 0.3   # [0.01, 100] a pose less sure than this (horizontal sigma) is not sent
    vision_origin_alt_m: 0.0  # [-500, 9000] altitude AMSL of the global origin sent with origin_lat/lon
    vision_carry_forward: true  # move a pose by PX4's displacement since its stamp, send it as of now
    vision_velocity: true     # send the localizer's velocity too (EKF2_EV_CTRL 5: bit 2 fuses it)
    vision_yaw: false         # send the pose's heading too (a localizer fitting it; EKF2_EV_CTRL 9)
    vision_yaw_sigma_deg: 1.0 # [0.01, 90] the heading's sigma where the pose gives none
    # outputs
    state_rate_hz: 10.0
    pose_rate_hz: 20.0
    frame_id: "map"
