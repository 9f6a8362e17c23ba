#!/usr/bin/env bash
# Sets everything up, builds the sculptor and starts it. With a display it opens the window
# (any arguments go to ballmouse-sculpt, e.g. --demo or --serial /dev/ttyUSB0). Without one it
# plays the bundled demo session under Xvfb and writes the penguin's mesh and a screenshot.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default --target ballmouse-sculpt ballmouse

if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec build/ballmouse-sculpt "$@"
fi

out=build/demo
mkdir -p "$out"
echo "== No display: playing the demo session (a penguin sculpted from a sphere) under Xvfb"
xvfb-run -a -s '-screen 0 1280x720x24' \
  build/ballmouse-sculpt --demo --exit-after-replay --size 1280x720 --no-device \
  --save "$out/penguin.ply" --screenshot "$out/penguin.png" "$@"
echo "== The sculpted mesh: $out/penguin.ply"
echo "   A screenshot of the last frame: $out/penguin.png"
echo "   On a desktop, run build/ballmouse-sculpt --demo to watch it being sculpted."
