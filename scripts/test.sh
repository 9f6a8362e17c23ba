#!/usr/bin/env bash
# Sets everything up and runs every test: the g++ build (firmware side, unit, emulator and
# system tests), the clang build with address and undefined sanitizers plus fuzz smoke runs, and
# the clang build with ThreadSanitizer over the tests whose sources run threads.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
cmake --preset default
cmake --build --preset default
ctest --preset default
cmake --preset sanitize
cmake --build --preset sanitize
ctest --preset sanitize
cmake --preset tsan
cmake --build --preset tsan
ctest --preset tsan
