#!/usr/bin/env bash
# colcon build of the ROS packages (interfaces + ament_python nodes) into install/.
set -euo pipefail
cd "$(dirname "$0")/.."
. .venv/bin/activate
if [ "${ROS_DISTRO:-}" != "jazzy" ]; then
  # The venv is the ROS prefix when ROS comes from wheels.
  export AMENT_PREFIX_PATH=$VIRTUAL_ENV CMAKE_PREFIX_PATH=$VIRTUAL_ENV
fi
# --base-paths keeps colcon from crawling .venv; the wheels' colcon has no package selection.
if [ "${ROS_DISTRO:-}" != "jazzy" ]; then
  # composition_interfaces (launch_ros imports it; apt's ros-jazzy-composition-interfaces on a
  # full ROS install) from the vendored, read-only jazzy sources: colcon builds out of source
  vendor=${SKYPILOT_VENDOR:-../shared/vendor/ros2-launch}
  [ -f "$vendor/composition_interfaces/package.xml" ] || {
    echo "[setup] error: $vendor/composition_interfaces not found: set SKYPILOT_VENDOR to the ros2-launch sources" >&2
    exit 1; }
  colcon --log-base log build --symlink-install --event-handlers console_direct- \
    --base-paths "$vendor/composition_interfaces" \
    --cmake-args -DPython3_EXECUTABLE="$VIRTUAL_ENV/bin/python" -DBUILD_TESTING=OFF
fi
colcon --log-base log build --symlink-install \
  --event-handlers console_direct- \
  --base-paths skypilot_msgs skypilot_common skypilot_localization skypilot_planner skypilot_bridge skypilot_bringup skypilot_view skypilot_fleet \
  --cmake-args -DPython3_EXECUTABLE="$VIRTUAL_ENV/bin/python" -DBUILD_TESTING=OFF
