#!/usr/bin/env bash
# Whole-process time of `lablight SCENE --output x.png` (1280x720, EGL, DISPLAY unset) for a
# scatter of data/models/crate.obj of 1 to 100,000 copies, one copy per 4 square units of
# ground, as CSV on stdout: build,copies,seconds,max_rss_kb (the median of 3 runs). Several
# build folders (one of an older commit, say) take turns at each count, so that a busy
# machine slows them alike.
# Usage: bench/scatter.sh [BUILD ...] [-- COPIES ...]   (default: build, and every count)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
builds=()
while [[ $# -gt 0 && $1 != -- ]]; do builds+=("$(realpath "$1")"); shift; done
[[ $# -gt 0 ]] && shift
counts=("$@")
[[ ${#builds[@]} -gt 0 ]] || builds=("$(realpath build)")
[[ ${#counts[@]} -gt 0 ]] || counts=(1 10 100 1000 10000 100000)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "build,copies,seconds,max_rss_kb"
for n in "${counts[@]}"; do
  half=$(python3 -c "import math; print(max(5.0, math.sqrt($n)))")
  cat > "$work/scatter.json" <<JSON
{"version": 1,
 "lights": [{"type": "directional", "direction": [-0.4, -1.0, -0.5], "color": [0.8, 0.8, 0.8], "ambient": 0.15}],
 "objects": [{"scatter": {"model": "$root/data/models/crate.obj", "count": $n, "seed": 8,
   "min": [-$half, 0, -$half], "max": [$half, 0, $half], "random_yaw": true}}]}
JSON
  for build in "${builds[@]}"; do
    # The build's own libraries, also for a copied build whose run path points elsewhere.
    for run in 1 2 3; do
      env -u DISPLAY LD_LIBRARY_PATH="$build/lib" /usr/bin/time -f "%e %M" -o "$work/time" \
        "$build/bin/lablight" "$work/scatter.json" --output "$work/x.png" --quiet
      cat "$work/time"
    done | sort -n | sed -n 2p | awk -v b="$build" -v n="$n" '{ print b "," n "," $1 "," $2 }'
  done
done
