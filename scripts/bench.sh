#!/usr/bin/env bash
# Builds and runs every benchmark (optimised build); figures depend on the machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default --target bench
# The renderer and window benchmarks need a display: without one they run under Xvfb (llvmpipe).
display=()
if [ -z "${DISPLAY:-}" ]; then
  display=(xvfb-run -a -s '-screen 0 1280x720x24')
fi
for program in build/bench/*_bench; do
  echo "== $program"
  if [ "$(basename "$program")" = serve_latency_bench ]; then
    # It starts a spacenavd of its own, which binds /run/spnav.sock.
    tests/input/run_in_private_run.sh "$program"
  else
    "${display[@]}" "$program"
  fi
done
