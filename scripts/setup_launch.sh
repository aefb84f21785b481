#!/usr/bin/env bash
# ROS 2 launch (`launch`, `launch_xml`, `launch_yaml`, `launch_ros`) into .venv from the
# unmodified jazzy sources in $SKYPILOT_VENDOR (default ../shared/vendor/ros2-launch; commits and
# licences in its README), when ROS comes from PyPI wheels: these packages are not on the registry.
# composition_interfaces, which launch_ros imports, is built by scripts/build_ws.sh like
# skypilot_msgs. With ROS_DISTRO=jazzy sourced they come from apt (ros-jazzy-launch-ros) and this
# only checks that they import. Idempotent: a package already installed at the vendored version is
# left alone. Docs: docs/launch.md.
set -euo pipefail
exec 2> >(grep -v "is ignored: it is neither a file nor a directory" >&2)
cd "$(dirname "$0")/.."
PY=.venv/bin/python
if [ "${ROS_DISTRO:-}" = "jazzy" ]; then
  "$PY" -c 'import launch, launch_ros' 2>/dev/null || {
    echo "[setup] error: ROS_DISTRO=jazzy but launch_ros does not import: apt install ros-jazzy-launch-ros" >&2
    exit 1; }
  echo "[setup] launch and launch_ros from the system ROS 2"
  exit 0
fi
VENDOR=${SKYPILOT_VENDOR:-../shared/vendor/ros2-launch}
for pkg in launch launch_xml launch_yaml launch_ros; do
  [ -f "$VENDOR/$pkg/setup.py" ] || {
    echo "[setup] error: $VENDOR/$pkg/setup.py not found: set SKYPILOT_VENDOR to the ros2-launch sources" >&2
    exit 1; }
done
# their pure-Python dependencies, pinned (requirements/launch.txt, lock.txt)
"$PY" -m pip install -q -c requirements/lock.txt -r requirements/launch.txt
# the vendored trees are read-only and pip builds in the source folder: build from a copy
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for pkg in launch launch_xml launch_yaml launch_ros; do  # dependency order
  want=$(sed -n "s/^ *version='\([^']*\)'.*/\1/p" "$VENDOR/$pkg/setup.py" | head -1)
  have=$("$PY" -c "import importlib.metadata as m; print(m.version('$pkg'))" 2>/dev/null || true)
  if [ "$have" = "$want" ]; then
    continue
  fi
  cp -r "$VENDOR/$pkg" "$work/$pkg"
  chmod -R u+w "$work/$pkg"
  rm -rf "$work/$pkg/build" "$work/$pkg"/*.egg-info
  "$PY" -m pip install -q --no-deps --no-build-isolation "$work/$pkg"
  echo "[setup] $pkg $want installed from $VENDOR/$pkg"
done
