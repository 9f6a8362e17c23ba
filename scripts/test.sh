#!/usr/bin/env bash
# Sets everything up and runs every test: the g++ build (firmware side, unit, emulator, sculpt,
# window and system tests), the clang build with address and undefined sanitizers over every
# host program but the window, plus fuzz smoke runs, and the clang build with ThreadSanitizer
# over the tests whose sources run threads. A test ctest skips fails the run here.
set -euo pipefail
cd "$(dirname "$0")/.."

# ctest itself counts a skipped test as passed.
run_tests() {
  local log
  log=$(mktemp)
  ctest --preset "$1" | tee "$log"
  if grep -q '(Skipped)$' "$log"; then
    echo "scripts/test.sh: the tests above marked (Skipped) did not run: that is a failure" >&2
    rm -f "$log"
    exit 1
  fi
  rm -f "$log"
}

scripts/setup.sh
cmake --preset default
cmake --build --preset default
run_tests default
cmake --preset sanitize
cmake --build --preset sanitize
run_tests sanitize
cmake --preset tsan
cmake --build --preset tsan
run_tests tsan
