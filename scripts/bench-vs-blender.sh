#!/usr/bin/env bash
# Side by side with Debian's Blender, in one run: a proportional-editing translate (SMOOTH) on a
# 655,362-vertex icosphere at 10 % and 100 % reach against our begin + update + commit, and
# binary PLY and STL import and export of a 1M-triangle mesh. Each step is timed inside its own
# program around the step only; the table gives the medians of --repeat runs (wall clock and CPU
# time), the ratios (Blender / ours), the goal, and the machine's load when the pair ran.
#
#   scripts/bench-vs-blender.sh [--install] [--repeat N]
#     --install   install Debian's blender (apt-get, as root) when it is missing
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
  echo "usage: scripts/bench-vs-blender.sh [--install] [--repeat N]" >&2
  exit 2
}

install=false
repeat=3
while [ $# -gt 0 ]; do
  case "$1" in
    --install) install=true ;;
    --repeat)
      [ $# -ge 2 ] && [[ "$2" =~ ^[1-9][0-9]?$ ]] || usage
      repeat=$2
      shift
      ;;
    *) usage ;;
  esac
  shift
done

if ! command -v blender >/dev/null; then
  if ! $install; then
    echo "bench-vs-blender: blender is not installed; run scripts/bench-vs-blender.sh --install" \
      "(as root: apt-get install blender; with its dependencies about 180 MB to fetch and" \
      "660 MB on disk)" >&2
    exit 1
  fi
  if [ "$(id -u)" -ne 0 ]; then
    echo "bench-vs-blender: --install needs root (apt-get install blender)" >&2
    exit 1
  fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y blender
fi

cmake --preset default >/dev/null
cmake --build --preset default --target ballmouse_steps >/dev/null

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Our side, in one place: the step, its arguments, one result line.
ours() {
  build/bench/ballmouse_steps "$@"
}

theirs() {
  blender -b --factory-startup --python-exit-code 1 --python bench/blender/blender_steps.py \
    -- "$@" 2>&1 | grep -E '^(deform|import|export)' ||
    {
      echo "bench-vs-blender: blender failed on: $*" >&2
      exit 1
    }
}

load() {
  cut -d' ' -f1-3 /proc/loadavg
}

ours make "$work/sphere.ply"
ours make "$work/sphere.stl"

# The CPU columns are the processes' CPU time, which a loaded machine stretches less than the
# wall clock.
printf '%-19s %10s %8s %6s %10s %8s %6s %4s %17s  %s\n' step "Blender ms" "ours ms" ratio \
  "Blender cpu" "ours cpu" ratio goal "count (B / ours)" "load (1, 5, 15 min) before -> after"
# Each row: a label, the goal, then the step and its arguments as both programs take them.
compare() {
  local label=$1 goal=$2
  shift 2
  local before blender ballmouse
  before=$(load)
  blender=$(theirs "$@")
  ballmouse=$(ours "$@")
  read -r _ _ blender_median _ blender_count blender_cpu <<<"$blender"
  read -r _ _ ours_median _ ours_count ours_cpu <<<"$ballmouse"
  printf '%-19s %10s %8s %5.1fx %10s %8s %5.1fx %4s %17s  %s -> %s\n' "$label" \
    "$blender_median" "$ours_median" "$(awk "BEGIN { print $blender_median / $ours_median }")" \
    "$blender_cpu" "$ours_cpu" "$(awk "BEGIN { print $blender_cpu / $ours_cpu }")" "$goal" \
    "$blender_count / $ours_count" "$before" "$(load)"
}

# Vertices moved: the two icospheres place their vertices differently, so the counts differ a
# little. Triangles read or written: the same file, the same count.
compare "deform 10 % reach" 50x deform 0.1 "$repeat"
compare "deform 100 % reach" 50x deform 1 "$repeat"
compare "import binary PLY" 10x import "$work/sphere.ply" "$repeat"
compare "import binary STL" 10x import "$work/sphere.stl" "$repeat"
compare "export binary PLY" - export "$work/sphere.ply" "$repeat"
compare "export binary STL" - export "$work/sphere.stl" "$repeat"
