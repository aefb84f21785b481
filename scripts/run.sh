#!/usr/bin/env bash
# Run a command inside the project environment: scripts/run.sh pytest -q
set -eo pipefail
. "$(dirname "$0")/env.sh"
exec "$@"
