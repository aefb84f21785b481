#!/usr/bin/env bash
# Create .venv with pinned dependencies. Two modes:
#  * ROS_DISTRO=jazzy already sourced (Jetson, apt ROS): the venv sees the system ROS
#    (--system-site-packages) and gets the core and ML requirements under the lock file.
#  * otherwise: ROS 2 Jazzy comes from PyPI wheels (requirements/ros-wheels.txt).
set -euo pipefail
# pip warns about every missing folder of the offline index mirrors; that is noise here.
exec 2> >(grep -v "is ignored: it is neither a file nor a directory" >&2)
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
VENV=.venv
if [ "${ROS_DISTRO:-}" = "jazzy" ]; then
  echo "[setup] ROS_DISTRO=jazzy is sourced: using the system ROS 2, not the PyPI wheels"
  [ -x "$VENV/bin/python" ] || "$PY" -m venv --system-site-packages "$VENV"
  # the lock file's pins and the ML requirements, as on the wheel path. torch: a torch the venv
  # already sees (NVIDIA's JetPack wheel, with CUDA, installed first) is kept; else the lock's.
  cons=requirements/lock.txt ml=requirements/ml.txt
  if "$VENV/bin/python" -c 'import torch' 2>/dev/null; then
    tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
    grep -v '^torch==' requirements/lock.txt > "$tmp/lock.txt"
    grep -v '^torch==' requirements/ml.txt > "$tmp/ml.txt"
    cons=$tmp/lock.txt ml=$tmp/ml.txt
    echo "[setup] keeping torch $("$VENV/bin/python" -c 'import torch; print(torch.__version__)')"
  fi
  "$VENV/bin/pip" install -q -c "$cons" -r requirements/core.txt -r "$ml"
else
  [ -x "$VENV/bin/python" ] || "$PY" -m venv "$VENV"
  "$VENV/bin/pip" install -q -c requirements/lock.txt \
    -r requirements/ros-wheels.txt -r requirements/core.txt -r requirements/ml.txt
fi
"$VENV/bin/pip" install -q --no-deps --no-build-isolation -e .
echo "[setup] venv ready: $("$VENV/bin/python" --version)"
