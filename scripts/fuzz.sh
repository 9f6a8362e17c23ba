#!/usr/bin/env bash
# The long fuzz run: every libFuzzer target for SECONDS each (default 600), one after another,
# on a corpus kept in build/fuzz-corpus/ between runs. Findings go to build/fuzz-findings/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}

scripts/setup.sh
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize
for fuzzer in build/sanitize/fuzz/fuzz_*; do
  name=$(basename "$fuzzer")
  seeds=tests/corpus/${name#fuzz_}
  [ -d "$seeds" ] || seeds=tests/corpus/serial
  mkdir -p "build/fuzz-corpus/$name" build/fuzz-findings
  echo "== $name for ${seconds}s"
  "$fuzzer" -max_total_time="$seconds" -timeout=10 -print_final_stats=1 \
    -artifact_prefix="build/fuzz-findings/$name-" "build/fuzz-corpus/$name" "$seeds"
done
