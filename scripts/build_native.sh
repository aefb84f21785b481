#!/usr/bin/env bash
# Compile the C search kernels (src/skypilot/native/*.c) into one shared library that
# skypilot.native loads with ctypes. No Python C API: any C11 compiler will do (gcc on a Jetson).
set -euo pipefail
cd "$(dirname "$0")/.."
CC=${CC:-cc}
# in lib/ (no __init__.py): pkgutil would take a .so beside the modules for an extension module
OUT=src/skypilot/native/lib/libskypilot_native.so
mkdir -p "$(dirname "$OUT")"
"$CC" -O2 -std=c11 -Wall -Wextra -Werror -fPIC -shared -o "$OUT.tmp" src/skypilot/native/*.c -lm
mv "$OUT.tmp" "$OUT"
echo "built $OUT"
