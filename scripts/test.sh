#!/usr/bin/env bash
# Sets everything up and runs every test: the g++ build (firmware side, unit, emulator and
# system tests) and the clang build with address and undefined sanitizers plus fuzz smoke runs.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
cmake --preset default
cmake --build --preset default
ctest --preset default
cmake --preset sanitize
cmake --build --preset sanitize
ctest --preset sanitize
