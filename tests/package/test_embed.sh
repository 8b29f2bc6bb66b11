#!/usr/bin/env bash
# The installed package as its users get it: installs this build into a staging folder,
# builds examples/embed against it alone, runs it and the installed lablight program
# with DISPLAY unset, checks their PNGs, and runs the Python test on the staged module.
#   test_embed.sh SOURCE_DIR BUILD_DIR WORK_DIR PYTHON PYTHON_SITE_DIR
set -euo pipefail
source=$1 build=$2 work=$3 python=$4 site=$5
stage=$work/stage
rm -rf "$work"
cmake --install "$build" --prefix "$stage" >/dev/null
cmake -S "$source/examples/embed" -B "$work/build" -DCMAKE_PREFIX_PATH="$stage" >/dev/null
cmake --build "$work/build"
unset DISPLAY
"$work/build/lablight_embed" "$work/embed.png"
"$python" "$source/tests/support/check_png.py" "$work/embed.png" 640 480
# The installed program finds its demo scene in <prefix>/share/lablight.
test -f "$stage/share/lablight/scenes/lab8.json"
(cd "$work" && "$stage/bin/lablight" --backend egl --resolution 320,240 --output "$work/lab8.png")
"$python" "$source/tests/support/check_png.py" "$work/lab8.png" 320 240
PYTHONPATH="$stage/$site" LABLIGHT_TEST_BACKEND=egl "$python" "$source/tests/package/test_python.py" "$work"
# Every installed header compiles against the installed package alone.
mkdir -p "$work/headers"
for header in "$stage"/include/lablight/*.h; do echo "#include <$(basename "$header")>"; done > "$work/headers/all.cxx"
echo 'int main() { return 0; }' >> "$work/headers/all.cxx"
cat > "$work/headers/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(headers CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(LabLight REQUIRED)
add_executable(every_header all.cxx)
target_link_libraries(every_header PRIVATE LabLight::LabLight)
CMAKE
cmake -S "$work/headers" -B "$work/headers/build" -DCMAKE_PREFIX_PATH="$stage" >/dev/null
cmake --build "$work/headers/build" >/dev/null
