#!/usr/bin/env bash
# lablight --batch over 100 small scenes (one crate each, seen from 100 angles, 160x90 on
# EGL): wall time with -j 1 and -j 2, in batch workers and with a process per case, and one
# case's time in its own process split into process start (--version), context and an
# empty frame (a scene with no objects), and the rest (import, shader compile, render),
# each the median of 10 runs.
# Usage: bench/batch.sh [build-dir] [work-dir]
set -euo pipefail
build=$(realpath "${1:-build}") work=${2:-$build/bench/batch}
lablight=$build/bin/lablight
source=$(dirname "$(realpath "$0")")/..
rm -rf "$work" && mkdir -p "$work/scenes"
unset DISPLAY
python3 - "$work" "$source" <<'PY'
import json, math, sys
work, source = sys.argv[1], sys.argv[2]
cases = []
for i in range(100):
    angle = 2 * math.pi * i / 100
    scene = {"version": 1, "camera": {"position": [4 * math.sin(angle), 2, 4 * math.cos(angle)],
                                      "focal_point": [0, 0.5, 0], "view_angle": 30},
             "objects": [{"model": f"{source}/data/models/crate.obj"}]}
    json.dump(scene, open(f"{work}/scenes/s{i:03}.json", "w"))
    cases.append({"name": f"s{i:03}", "scene": f"scenes/s{i:03}.json", "baseline": f"baselines/s{i:03}.png",
                  "options": ["--resolution", "160,90"], "backend": "egl"})
json.dump({"version": 1, "cases": cases}, open(f"{work}/manifest.json", "w"))
json.dump({"version": 1, "objects": []}, open(f"{work}/empty.json", "w"))
PY
mkdir -p "$work/baselines"
"$lablight" --batch "$work/manifest.json" --report "$work/update" --update-baselines --quiet
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
minus() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f\n", a - b }'; }
seconds() { local start; start=$(date +%s.%N); "$@" >/dev/null 2>&1 || true; minus "$(date +%s.%N)" "$start"; }
for jobs in 1 2; do
  workers=$(seconds "$lablight" --batch "$work/manifest.json" --report "$work/report-j$jobs" -j $jobs)
  each=$(seconds "$lablight" --batch "$work/manifest.json" --report "$work/report-each-j$jobs" -j $jobs --process-per-case)
  echo "-j $jobs: workers $workers s, a process per case $each s for 100 cases"
done
start=$(for i in $(seq 10); do seconds "$lablight" --version; done | median)
empty=$(for i in $(seq 10); do seconds "$lablight" "$work/empty.json" --backend egl --resolution 160,90 --output "$work/empty.png"; done | median)
case=$(for i in $(seq 10); do seconds "$lablight" "$work/scenes/s000.json" --backend egl --resolution 160,90 --output "$work/one.png" --reference "$work/baselines/s000.png"; done | median)
echo "one case: $case s = process start $start s + context and empty frame $(minus "$empty" "$start") s + import, shaders and render $(minus "$case" "$empty") s"
