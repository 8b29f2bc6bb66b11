#!/usr/bin/env bash
# A 1M-cell .vtu coloured by its point array to a 1280x720 PNG, whole process, lablight and
# F3D (Debian's f3d, packages.txt) in turn, five rounds in one run: wall time, CPU time
# (user + system) and peak RSS of each, then the medians and their ratios.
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
measure() { /usr/bin/time -f "%e %U %S %M" "\$@" 2>&1 >/dev/null | tail -1; }
for round in 1 2 3 4 5; do
  echo "lablight \$(measure "$lablight" "$work/wavelet-1M.vtu" --scalars RTData --backend x \
    --resolution 1280,720 --output "$work/lablight.png" --quiet)"
  echo "f3d \$(measure f3d "$work/wavelet-1M.vtu" --scalars=RTData --resolution=1280,720 \
    --output="$work/f3d.png")"
done
RUN
xvfb-run -a -s "-screen 0 1920x1080x24" bash "$work/run.sh" | tee "$work/rounds.txt"
# Per tool: the medians of wall s, CPU s and peak MiB; then lablight's over F3D's.
awk '{ wall[$1] = wall[$1] " " $2; cpu[$1] = cpu[$1] " " ($3 + $4); mem[$1] = mem[$1] " " $5 / 1024 }
  function median(list,   n, v, i, j, t) {
    n = split(list, v, " "); for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
    return v[int((n + 1) / 2)] }
  END { for (tool in wall) { w[tool] = median(wall[tool]); c[tool] = median(cpu[tool]); m[tool] = median(mem[tool])
          printf "%-8s median %.2f s wall, %.2f s CPU, %.0f MiB\n", tool, w[tool], c[tool], m[tool] }
        printf "lablight / f3d: %.2fx wall, %.2fx CPU, %.2fx memory\n", w["lablight"] / w["f3d"], c["lablight"] / c["f3d"], m["lablight"] / m["f3d"] }' "$work/rounds.txt"
