#!/usr/bin/env bash
# Sets everything up, builds, and shows ballmouse at work: an emulated Spaceball 4000 FLX is
# initialised the way the bridge does it, and its serial bytes are decoded into events.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default --target ballmouse
echo "== A Spaceball 4000 FLX, found, identified and initialised; one 16 s tour of the ball:"
build/ballmouse emulate --model 4000flx --offline - --duration 22 | build/ballmouse decode
echo "== Try it live: build/ballmouse emulate --model 4000flx --link /tmp/spaceball"
echo "   then point spacenavd or any serial program at /tmp/spaceball."
