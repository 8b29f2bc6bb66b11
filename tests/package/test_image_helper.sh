#!/usr/bin/env bash
# The CTest helper as a project that uses LabLight gets it: installs this build into a
# staging folder, configures a copy of examples/image-test against it alone, and runs its
# tests: they pass on its baseline, and fail (with the render and its heat map written)
# once the baseline is another picture; then lablight.testing from the staged package, which
# finds the staged lablight beside it.
#   test_image_helper.sh SOURCE_DIR BUILD_DIR WORK_DIR PYTHON PYTHON_SITE_DIR
set -euo pipefail
source=$1 build=$2 work=$3 python=$4 site=$5
stage=$work/stage
rm -rf "$work"
cmake --install "$build" --prefix "$stage" >/dev/null
test -f "$stage/lib/cmake/LabLight/LabLightTesting.cmake"
cp -r "$source/examples/image-test" "$work/project"
cmake -S "$work/project" -B "$work/build" -DCMAKE_PREFIX_PATH="$stage" >/dev/null
ctest --test-dir "$work/build" -N | grep -q "Total Tests: 2"
ctest --test-dir "$work/build" --output-on-failure
# Another baseline of the same size: both backends must fail and write what they saw.
env -u DISPLAY "$stage/bin/lablight" "$work/project/quad.json" --backend egl --resolution 160,90 \
  --background 1,1,1 --output "$work/project/quad.png"
if ctest --test-dir "$work/build" >"$work/failing.log" 2>&1; then
  echo "the image tests passed against another baseline" >&2
  exit 1
fi
grep -q "0% tests passed, 2 tests failed out of 2" "$work/failing.log"
for backend in egl osmesa; do
  test -f "$work/build/quad.$backend.png"
  test -f "$work/build/quad.$backend.diff.png"
done
unset DISPLAY
PYTHONPATH="$stage/$site" "$python" -c \
  "import lablight.testing as t, sys; sys.exit(t.executable() != '$stage/bin/lablight')"
PYTHONPATH="$stage/$site" "$python" "$source/tests/package/test_python_testing.py" "$work"
