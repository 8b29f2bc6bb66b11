#!/usr/bin/env bash
# The import curve: vtkLabOBJImporter against vtkOBJImporter on grids of about 100k, 1M and
# 4M triangles (vt, vn, four textured materials; make_bench_obj.py), medians of 5
# alternating runs, peak memory per import. Writes OUT/import.csv (one row per file and
# importer: the curve) and OUT/import-runs.csv (every run).
# usage: bench/import_curve.sh [--smoke] [OUT]   (OUT default build/bench/curve)
#   --smoke: grids of 32 and 288 triangles, one run, and the CSV checked: for CI, untimed.
#   LABLIGHT_BIN: the folder of bench_obj_import (default build/bin)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sides=(224 708 1415) # 2 * side^2 triangles: 100,352, 1,002,528, 4,004,450
runs=5
smoke=false
if [ "${1:-}" = --smoke ]; then
  smoke=true
  sides=(4 12)
  runs=1
  shift
fi
out=${1:-$root/build/bench/curve}
bin=${LABLIGHT_BIN:-$root/build/bin}
mkdir -p "$out"
models=()
for side in "${sides[@]}"; do
  model=$out/grid$side.obj
  # Written once: the generator is deterministic, and the large files take a while.
  [ -f "$model" ] && [ "$model" -nt "$root/bench/make_bench_obj.py" ] || python3 "$root/bench/make_bench_obj.py" "$model" "$side"
  models+=("$model")
done
"$bin/bench_obj_import" --runs "$runs" --csv "$out/import.csv" --runs-csv "$out/import-runs.csv" "${models[@]}"
if $smoke; then
  python3 "$root/bench/check_import_csv.py" "$out/import.csv" "$out/import-runs.csv" "${sides[@]}"
fi
