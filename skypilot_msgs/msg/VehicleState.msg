# The autopilot as the MAVLink bridge sees it.
std_msgs/Header header
bool connected                  # heartbeat from the autopilot within the link timeout
bool armed
string flight_mode              # PX4 mode name: MANUAL, POSCTL, OFFBOARD, AUTO.MISSION, AUTO.LOITER ...
string link_mode                # offboard or mission
geometry_msgs/Point position_enu  # metres, ENU, field origin
float32 heading_enu             # rad, yaw from east, counter-clockwise
float32 battery_remaining       # [0, 1], -1 when unknown
float32 battery_voltage         # V, NaN when unknown
uint32 mission_current          # index of the item being flown
uint32 mission_total            # items in the uploaded mission, 0 = none
uint32 cells_reached
bool holding                    # the bridge commanded hold (geofence breach, link loss, operator)
string status_text              # latest STATUSTEXT or bridge message
# Structured health (set from the bridge's state machine; /diagnostics says the same, so no
# consumer needs to read status_text)
uint8 HEALTH_OK=0
uint8 HEALTH_WARN=1
uint8 HEALTH_ERROR=2
uint8 health                    # HEALTH_*: the bridge's /diagnostics level
string health_message           # why, when not HEALTH_OK
string bridge_state             # starting, idle, flying, awaiting_plan, replan_hold, holding,
                                # landing, returning, breach, failsafe, link_lost
string lifecycle_state          # the node's: unconfigured, inactive, active (published while active)
bool link_lost                  # the link was up and is down now (PX4 acts on its own failsafe)
bool geofence_breach            # flying outside the field + margin: held, then landed if it lasts
bool failsafe                   # PX4 left OFFBOARD on its own while the bridge flew: held
string replan_needed            # why the last plan was refused at the vehicle's cell ("" = none)
bool field_ok                   # the field geometry is known and agrees with the map
