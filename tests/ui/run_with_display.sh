#!/bin/sh
# Runs a GUI test program on the current X display, or under a virtual one (Xvfb) when there is none.
if [ -n "${DISPLAY:-}" ]; then exec "$@"; fi
if command -v xvfb-run >/dev/null 2>&1; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
fi
echo "run_with_display.sh: no DISPLAY and no xvfb-run (scripts/setup.sh installs xvfb)" >&2
exit 1
