#!/usr/bin/env bash
# Builds and runs every benchmark (optimised build); figures depend on the machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default --target bench
for program in build/bench/*_bench; do
  echo "== $program"
  "$program"
done
