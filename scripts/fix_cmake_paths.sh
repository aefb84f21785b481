#!/usr/bin/env bash
# The ROS wheels' exported CMake targets name include folders of the machine they were
# built on (/opt/python/cp311-cp311/...). Point them at this venv's Python and numpy.
# Idempotent: once rewritten, grep finds nothing. No-op with an apt ROS install.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=$(pwd)/.venv
[ -d "$VENV/share" ] || exit 0
files=$(grep -rl /opt/python/cp311-cp311 "$VENV/share" --include='*.cmake' 2>/dev/null || true)
[ -n "$files" ] || exit 0
inc=$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["include"])')
npinc=$("$VENV/bin/python" -c 'import numpy; print(numpy.get_include())')
for f in $files; do
  sed -i -e "s#/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include#${npinc}#g" \
         -e "s#/opt/python/cp311-cp311/include/python3.11#${inc}#g" "$f"
done
echo "[setup] rewrote build-machine include paths in $(echo "$files" | wc -l) CMake files"
