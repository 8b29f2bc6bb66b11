#!/usr/bin/env bash
# One file rendered to a 1280x720 PNG by lablight and by F3D (Debian's f3d) in turn, whole
# process, ROUNDS rounds alternating in one run, both under one Xvfb (Debian's F3D has only
# VTK's X window; lablight on its x backend). Prints a line per run:
# "TOOL WALL_S USER_S SYS_S PEAK_KIB" (GNU time; peak memory is the OS's maximum RSS). Without
# f3d installed, lablight alone; a run that fails ends the rounds with its status.
# Usage: bench/whole_process.sh LABLIGHT FILE ROUNDS OUT_DIR [LABLIGHT_OPTION ...] -- [F3D_OPTION ...]
set -euo pipefail
lablight=$1 file=$2 rounds=$3 out=$4
shift 4
ours=() theirs=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do ours+=("$1"); shift; done
[ $# -gt 0 ] && shift
theirs=("$@")
mkdir -p "$out"
{
  echo 'set -e'
  printf 'measure() { /usr/bin/time -o %q -f "%%e %%U %%S %%M" "$@" >/dev/null 2>&1 && cat %q; }\n' \
    "$out/time" "$out/time"
  echo "for round in \$(seq $rounds); do"
  printf 't=$(measure %q %q --backend x --resolution 1280,720 --output %q --quiet' \
    "$lablight" "$file" "$out/lablight.png"
  [ ${#ours[@]} -eq 0 ] || printf ' %q' "${ours[@]}"
  echo '); echo "lablight $t"'
  if command -v f3d >/dev/null; then
    printf 't=$(measure f3d %q --resolution=1280,720 --output=%q' "$file" "$out/f3d.png"
    [ ${#theirs[@]} -eq 0 ] || printf ' %q' "${theirs[@]}"
    echo '); echo "f3d $t"'
  fi
  echo done
} > "$out/rounds.sh"
xvfb-run -a -s "-screen 0 1920x1080x24" bash "$out/rounds.sh"
