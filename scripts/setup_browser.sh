#!/usr/bin/env bash
# Headless Chromium for the console page's browser test (test/ros/test_live_view_browser.py):
# Debian's chromium and chromium-driver (selenium drives /usr/bin/chromium; no browser download).
# Best effort: without root or apt the test skips and says why; set-up does not fail on it.
set -uo pipefail
if [ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ]; then
  exit 0
fi
if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null; then
  echo "[setup] no root or apt-get: chromium not installed (the console's browser test will skip)"
  exit 0
fi
echo "[setup] installing Debian chromium + chromium-driver for the console's browser test"
export DEBIAN_FRONTEND=noninteractive
if ! { apt-get update -q >/dev/null && apt-get install -y -q chromium chromium-driver >/dev/null; }; then
  echo "[setup] chromium could not be installed (the console's browser test will skip)"
fi
exit 0
