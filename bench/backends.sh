#!/usr/bin/env bash
# Median frame time of one 1280x720 render (20 frames) on each backend, one after another.
# Usage: bench/backends.sh [build-dir]
set -euo pipefail
bin=${1:-build}/bin/bench_backends
run() { "$@" --benchmark_format=console 2>/dev/null | grep -E '_median' | sed "s/^/$backend: /"; }
backend=egl;    run env -u DISPLAY LABLIGHT_BENCH_BACKEND=egl "$bin"
backend=osmesa; run env -u DISPLAY LABLIGHT_BENCH_BACKEND=osmesa LD_PRELOAD=libOSMesa.so.8 "$bin"
backend=x;      run xvfb-run -a -s "-screen 0 1920x1080x24" env LABLIGHT_BENCH_BACKEND=x "$bin"
