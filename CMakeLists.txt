cmake_minimum_required(VERSION 3.16)
project(LabLight VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "The lighting of an OpenGL 4 lab, inside VTK")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# -Wpedantic is left out: VTK's macros are written `vtkTypeMacro(...);`, an extra `;` to it.
add_compile_options(-Wall -Wextra)
# A separate build (build/asan) runs the tests under AddressSanitizer and UBSan.
option(LABLIGHT_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(LABLIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(LabLightDependencies)

add_subdirectory(src/lib)
add_subdirectory(src/app)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
