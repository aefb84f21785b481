# Parameters of the planner and coverage_mapper nodes: ros2 run ... --ros-args --params-file planner.yaml
# Every key is the node's default (test/ros/test_parameters_docs.py checks it); meanings, ranges and what
# may change in flight: docs/parameters.md. In flight (ros2 param set /skypilot/planner ...): planner,
# c1, c2, c3, dr_budget, search_nodes, horizon, replan_on_cell_change, replan_when_on_course,
# llm_samples; everything else is read-only once the node runs.
planner:
  ros__parameters:
    planner: mission             # mission (default: obeys the instruction; grounded's plan without one) | grounded | lawnmower | greedy | reference | mcts | llm
    model_dir: ""                # planner llm: a local model directory (loaded once at start), e.g. models/skypilot-tiny
    llm_samples: 8               # planner llm (egocentric models): best of N walks in one batch; 1 = the single greedy answer
    horizon: 0                   # cells per plan; 0 = the whole remaining coverage
    replan_on_cell_change: true  # the paper's receding horizon: replan each time a cell is reached ...
    replan_when_on_course: false # ... unless it is the plan's next cell (the plan stands); true: always
    altitude_m: 0.8              # z of /skypilot/path and /skypilot/waypoint (the paper flies 0.8 m)
    hysteresis_m: 0.2            # a pose counts in a new cell once it is this far inside it, as the coverage_mapper counts it
    edge_margin_m: 0.5           # waypoints (focus sweeps) stay this far inside the field: the bridge's plan_margin_m
    frame_id: map
    no_fly_cells: [-1, -1]       # hard no-fly cells as flat x, y pairs, e.g. [3, 4, 3, 5]; no instruction lifts them
    c1: 1.0                      # score = c1 CR - c2 DR + c3 E
    c2: 0.0                      # > 0: stop before back-tracking that costs more DR than it gains CR
    c3: 1.0
    dr_budget: -1.0              # grounded / mission: highest CR whose mission DR stays within this fraction (0.015 = 1.5 %); negative = off
    search_nodes: 0              # grounded / mission: fixed search effort per plan (kernel nodes), same inputs give the same plans; 0 = the default fixed effort (also fixed)
    search_threads: 0            # grounded / mission on large fields: cold plans run this many searches at once (the shortest kept); 0 = 2 on 2+ cores
    instruction: ""              # instruction in force at start (operators publish /skypilot/instruction)
    instruction_min_interval_s: 0.1 # a flood of instructions is coalesced: at most one parsed per interval, the latest wins
    background_planning: auto    # auto: slow planners (llm, mcts) plan on a worker thread, so inputs and /diagnostics keep flowing; on | off
    instruction_parser: rules_then_llm # rules | llm | rules_then_llm (the best measured: the model reads only what the rules refuse softly, loaded at its first read); the model's reading passes the same checks and hard limits
    llm_backend: local           # reader's backend: local (the built-in SmolLM2 reader; missing: the rules read, ERROR on /diagnostics) | openai (GPT-4o, vLLM, llama-server, Ollama) | transformers (local directory)
    llm_model: ""                # served model name (openai; "" = "default"), model directory (transformers; local: "" = models/smollm2-135m-instruct)
    llm_base_url: http://127.0.0.1:8000/v1  # vLLM's default; llama-server :8080/v1, Ollama :11434/v1, OpenAI https://api.openai.com/v1
    llm_api_key_env: OPENAI_API_KEY  # environment variable holding the key (local servers need none)
    llm_timeout_s: 20.0          # per request; the instruction callback waits at most timeout x (retries + 1)
    llm_retries: 1               # on 429 / 5xx / timeouts / junk bodies, with exponential back-off
    llm_max_tokens: 512
    llm_extra_body: ""           # JSON merged into each request, e.g. '{"chat_template_kwargs": {"enable_thinking": false}}' for Qwen3 on vLLM
    llm_device: ""               # transformers: "" = cuda when present, else cpu
    llm_cache_dir: ""            # "" = no cache; a directory = identical instructions are answered from disk
    max_cells_per_side: 1024     # biggest map accepted (cells per side) ...
    max_cells: 262144            # ... (cells in all) ...
    max_memory_mb: 1024.0        # ... and memory of the planners' all-pairs closure (21 B x free cells^2): bigger maps are refused, counted on /diagnostics
    # who may publish each input, instructions only operators (docs/deployment.md)
    source_policy: ignore        # ignore: drop what does not continue the source's stream; merge: take all; strict: also refuse a sole stranger
    coverage_map_sources: [coverage_mapper]  # fnmatch patterns of node names, relative = this namespace
    pose_sources: [radar_localizer]
    operator_nodes: [demo_operator, /rviz2, /rviz, /regress_player, /bag_play, live_view]  # "*" = any node

coverage_mapper:
  ros__parameters:
    map_yaml: ""                 # map_server YAML to load and publish on /skypilot/map; empty = subscribe to it
    frame_id: map
    publish_period_s: 1.0        # /diagnostics period
    hysteresis_m: 0.2            # a new cell counts once the pose is this far inside it (border jitter)
    vehicle_pose_topic: ""       # "" = radar fixes on /skypilot/pose; vehicle_pose = the autopilot's (RTK) pose
    # radar perception (docs/perception.md): scans + poses -> log-odds occupancy -> new coverage obstacles
    scan_topic: scan             # LaserScan to map from; "" = no perception (obstacles only from the map)
    occupancy_resolution_m: 0.25 # pixel of the fine grid; must divide the coverage cell (2 m: 8 x 8 pixels)
    p_hit: 0.7                   # inverse sensor model: P(occupied) where a beam ended ...
    p_miss: 0.4                  # ... and where it crossed
    p_min: 0.12                  # clamping of the log-odds, so a changed world can overturn old evidence
    p_max: 0.97
    occupied_thresh: 0.65        # P above: confidently occupied
    free_thresh: 0.35            # P below: confidently free
    no_return_clears: true       # +inf / max-range beams clear free space out to range_max (REP-117 "no return")
    hit_splat: false             # true: a hit is shared bilinearly among the 4 pixels round it (fine lidar grids: docs/perception.md)
    min_occupied_pixels: 3       # confidently occupied pixels that make a coverage cell an obstacle
    allow_clearing_prior: false  # true: a prior-map obstacle seen free (clear_free_fraction, nothing occupied) is lifted
    clear_free_fraction: 0.8
    max_pose_outside_m: 10.0     # a scan pose farther than this outside the map is absurd: the scan is refused
    max_scan_pose_skew_s: 0.005  # a scan is mapped with a pose stamped this close to it, else interpolated between the two either side
    occupancy_publish_period_s: 1.0 # /skypilot/occupancy (the fine grid) period
    max_cells_per_side: 1024     # biggest map accepted (cells per side) ...
    max_cells: 262144            # ... (cells in all) ...
    max_memory_mb: 1024.0        # ... and memory; bigger maps are refused, counted on /diagnostics
    # who may publish each input (docs/deployment.md): a second publisher is an ERROR on /diagnostics
    source_policy: ignore        # ignore: drop what does not continue the source's stream; merge: take all; strict: also refuse a sole stranger
    pose_sources: [radar_localizer]  # fnmatch patterns of node names, relative = this namespace; "*" = any
    vehicle_pose_sources: [mavlink_bridge]
    scan_sources: ["*radar*"]
