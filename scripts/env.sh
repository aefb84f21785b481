# Source me: the venv, the ROS prefix and the built workspace, for tests, demo and your shell.
#   . scripts/env.sh
_sp_root=$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")/.." && pwd)
. "$_sp_root/.venv/bin/activate"
if [ "${ROS_DISTRO:-}" != "jazzy" ]; then
  export AMENT_PREFIX_PATH=$VIRTUAL_ENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}
  export CMAKE_PREFIX_PATH=$VIRTUAL_ENV${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}
fi
if [ -f "$_sp_root/install/local_setup.sh" ]; then
  COLCON_CURRENT_PREFIX="$_sp_root/install" . "$_sp_root/install/local_setup.sh"
fi
unset _sp_root
# DDS discovery stays on this host unless the user widens it (docs/deployment.md); each demo,
# replay and test run also claims a domain of its own (skypilot.domain) unless ROS_DOMAIN_ID is set
export ROS_AUTOMATIC_DISCOVERY_RANGE=${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}
