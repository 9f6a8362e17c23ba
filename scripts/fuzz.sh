#!/usr/bin/env bash
# The long fuzz campaign: scripts/fuzz.sh [SECONDS] runs every libFuzzer target at once for
# SECONDS (default 600), sharing the machine's cores, each on a corpus kept in
# build/fuzz-corpus/NAME/ between runs and seeded from tests/corpus/. Findings go to
# build/fuzz-findings/, each target's log to build/fuzz-logs/NAME.log; the end is a table of
# executions and findings per target, and the exit status is 1 when any target found something.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}

scripts/setup.sh
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize
mkdir -p build/fuzz-corpus build/fuzz-findings build/fuzz-logs

pids=()
names=()
for fuzzer in build/sanitize/fuzz/fuzz_*; do
  name=$(basename "$fuzzer")
  seeds=tests/corpus/${name#fuzz_}
  [ -d "$seeds" ] || seeds=tests/corpus/serial
  mkdir -p "build/fuzz-corpus/$name"
  nice -n 10 "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="build/fuzz-findings/$name-" \
    "build/fuzz-corpus/$name" "$seeds" >"build/fuzz-logs/$name.log" 2>&1 &
  pids+=($!)
  names+=("$name")
done
echo "fuzz.sh: ${#names[@]} targets for ${seconds}s each, at once; logs in build/fuzz-logs/"

failed=0
printf '%-32s %14s %s\n' target executions result
for i in "${!pids[@]}"; do
  name=${names[$i]}
  result=ok
  if ! wait "${pids[$i]}"; then
    result="FINDING: see build/fuzz-logs/$name.log and build/fuzz-findings/$name-*"
    failed=1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "build/fuzz-logs/$name.log" | tail -1)
  printf '%-32s %14s %s\n' "$name" "${runs:-?}" "$result"
done
exit $failed
