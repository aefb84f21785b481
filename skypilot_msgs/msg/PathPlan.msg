# A path plan P_t: the cells to fly, first element g_t is the next waypoint (adjacent to the
# vehicle's current cell). Moves are 4-connected.
std_msgs/Header header
uint32 plan_id                  # increases with every plan a planner node publishes
Cell start                      # the cell the plan starts from (not part of cells)
Cell[] cells
geometry_msgs/Point[] waypoints # ENU metres, the points to fly from the start: the cell centres,
                                # plus the k x k sub-cell sweeps of "search carefully" regions
string instruction              # the operator instruction this plan answers
string mission_spec_json        # how that instruction was understood (skypilot.mission.MissionSpec)
string backend                  # planner that produced it: grounded, lawnmower, greedy, mcts, llm ...
float32 predicted_coverage_rate # CR if the plan is flown to the end
float32 predicted_duplicate_rate
float32 compliance              # E(s, I) in [0, 1]
float32 planning_latency_s
string explanation
