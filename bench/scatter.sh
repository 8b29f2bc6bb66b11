#!/usr/bin/env bash
# Whole-process time of `lablight SCENE --output x.png` (1280x720, EGL, DISPLAY unset) for a
# scatter of data/models/crate.obj of 1 to 100,000 copies, as CSV on stdout:
# layout,build,copies,seconds,cpu_seconds,max_rss_kb (the run of median wall time out of
# RUNS, default 3; cpu_seconds, user and system, tells less of a busy machine). Layouts:
#   spread: one copy per 4 square units of ground, the camera and box growing with the count,
#           so the screen's cover stays alike and the cost of the copies themselves shows;
#   lab8:   lab8.json's box, camera and lights: the copies pile up (fill-bound on llvmpipe).
# Several build folders (one of an older commit, say) take turns at each count, so that a
# busy machine slows them alike.
# Usage: [RUNS=N] [LAYOUTS="spread lab8"] bench/scatter.sh [BUILD ...] [-- COPIES ...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
builds=()
while [[ $# -gt 0 && $1 != -- ]]; do builds+=("$(realpath "$1")"); shift; done
[[ $# -gt 0 ]] && shift
counts=("$@")
[[ ${#builds[@]} -gt 0 ]] || builds=("$(realpath build)")
[[ ${#counts[@]} -gt 0 ]] || counts=(1 10 100 1000 10000 100000)
runs=${RUNS:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# scene LAYOUT COPIES: the scene file on stdout.
scene() {
  local half camera box
  if [[ $1 == spread ]]; then
    half=$(python3 -c "import math; print(max(5.0, math.sqrt($2)))")
    camera=$(python3 -c "h = $half; print(f'[0, {0.75 * h}, {1.7 * h}]')")
    box="\"min\": [-$half, 0, -$half], \"max\": [$half, 0, $half]"
  else
    camera="[0, 7.5, 17]"
    box='"min": [-10, 0, -10], "max": [10, 0, 6]'
  fi
  cat <<JSON
{"version": 1,
 "camera": {"position": $camera, "focal_point": [0, 0.5, 0], "view_up": [0, 1, 0], "view_angle": 30},
 "lights": [
   {"type": "directional", "direction": [-0.4, -1.0, -0.5], "color": [0.35, 0.38, 0.5], "ambient": 0.15, "specular": 0.3},
   {"type": "point", "position": [-3.5, 1.6, 1.5], "color": [1.0, 0.7, 0.4], "range": 32, "ambient": 0.1, "specular": 1.0},
   {"type": "point", "position": [4, 1.2, -2.5], "color": [0.45, 0.7, 1.0], "range": 32, "ambient": 0.1, "specular": 1.0}],
 "objects": [{"scatter": {"model": "$root/data/models/crate.obj", "count": $2, "seed": 8, $box}}]}
JSON
}

echo "layout,build,copies,seconds,cpu_seconds,max_rss_kb"
for layout in ${LAYOUTS:-spread lab8}; do
  for n in "${counts[@]}"; do
    scene "$layout" "$n" > "$work/scatter.json"
    for build in "${builds[@]}"; do
      # The build's own libraries, also for a copied build whose run path points elsewhere.
      for ((run = 0; run < runs; run++)); do
        env -u DISPLAY LD_LIBRARY_PATH="$build/lib" /usr/bin/time -f "%e %U %S %M" -o "$work/time" \
          "$build/bin/lablight" "$work/scatter.json" --output "$work/x.png" --quiet
        cat "$work/time"
      done | sort -n | sed -n "$(((runs + 1) / 2))p" |
        awk -v l="$layout" -v b="$build" -v n="$n" '{ print l "," b "," n "," $1 "," $2 + $3 "," $4 }'
    done
  done
done
