#!/usr/bin/env bash
# Compile the C search kernels (src/skypilot/native/*.c) into one shared library that
# skypilot.native loads with ctypes. No Python C API: any C11 compiler will do (gcc on a Jetson).
set -euo pipefail
cd "$(dirname "$0")/.."
CC=${CC:-cc}
# in lib/ (no __init__.py): pkgutil would take a .so beside the modules for an extension module
OUT=src/skypilot/native/lib/libskypilot_native.so
mkdir -p "$(dirname "$OUT")"
# a temp file of this build's own, moved into place: a running process keeps its mapping, and two
# builds at once (make test in two clones of one tree) do not write into one file
TMP=$(mktemp "$OUT.XXXXXX")
trap 'rm -f "$TMP"' EXIT
"$CC" -O2 -std=c11 -Wall -Wextra -Werror -fPIC -shared -o "$TMP" src/skypilot/native/*.c -lm
chmod 755 "$TMP"
mv "$TMP" "$OUT"
echo "built $OUT"
