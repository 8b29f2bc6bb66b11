# A project's own image regression tests with LabLight's CTest helper: configure it with
#   cmake -S examples/image-test -B build-image-test -DCMAKE_PREFIX_PATH=<LabLight's prefix>
# then `ctest --test-dir build-image-test` renders quad.json headless and compares it.
cmake_minimum_required(VERSION 3.16)
project(LabLightImageTest LANGUAGES CXX)

find_package(LabLight 0.1 REQUIRED)
include(LabLightTesting)
enable_testing()

lablight_add_image_test(NAME quad SCENE quad.json BASELINE quad.png METRIC ssim
  BACKENDS egl osmesa OPTIONS --resolution 160,90)
