#!/usr/bin/env bash
# Command (b): install what is missing, build, and run every test (core, CLI, editor under Xvfb, interop,
# install + package). ZOO_PRESET picks the CMake preset (default release; CI uses "ci": warnings are errors).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/setup.sh
preset="${ZOO_PRESET:-release}"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
# The editor tests open real windows: run the whole suite under a virtual X server.
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset "$preset" -j2
else
  ctest --preset "$preset" -j2
fi
