#!/bin/sh
# Lab Surface on 2 ranks draws what it draws on 1: each rank lights its share of the data with
# the camera of the frame (ParaView gives it to each rank as the frame starts).
# Usage: test_ranks_agree.sh OUTDIR
set -eu
here=$(dirname "$0")
pvbatch=$here/../../scripts/pvbatch
"$pvbatch" --np 1 "$here/ranks_render.py" "$1/ranks_1.png"
"$pvbatch" --np 2 "$here/ranks_render.py" "$1/ranks_2.png"
"$pvbatch" "$here/compare_images.py" "$1/ranks_1.png" "$1/ranks_2.png"
