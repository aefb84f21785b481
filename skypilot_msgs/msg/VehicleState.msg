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
