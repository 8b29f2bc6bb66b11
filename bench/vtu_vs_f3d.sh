#!/usr/bin/env bash
# A 1M-cell .vtu coloured by its point array to a 1280x720 PNG, whole process, lablight and
# F3D (Debian's f3d, packages.txt) in turn, three rounds in one run: wall time and peak RSS.
# Both run under one Xvfb (Debian's F3D has only VTK's X window); lablight on its x backend.
# Usage: bench/vtu_vs_f3d.sh [build-dir] [work-dir]
set -euo pipefail
build=$(realpath "${1:-build}") work=${2:-$build/bench/vtu}
lablight=$build/bin/lablight
source=$(dirname "$(realpath "$0")")
mkdir -p "$work"
[ -f "$work/wavelet-1M.vtu" ] || /usr/bin/python3 "$source/make_bench_vtu.py" "$work/wavelet-1M.vtu"
cat > "$work/run.sh" <<RUN
set -eu
measure() { /usr/bin/time -f "%e s %M KiB" "\$@" 2>&1 >/dev/null | tail -1; }
for round in 1 2 3; do
  echo "round \$round: lablight \$(measure "$lablight" "$work/wavelet-1M.vtu" --scalars RTData --backend x \
    --resolution 1280,720 --output "$work/lablight.png" --quiet)"
  echo "round \$round: f3d      \$(measure f3d "$work/wavelet-1M.vtu" --scalars=RTData --resolution=1280,720 \
    --output="$work/f3d.png")"
done
RUN
xvfb-run -a -s "-screen 0 1920x1080x24" bash "$work/run.sh"
