cmake_minimum_required(VERSION 3.16)
project(LabLight VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "The lighting of an OpenGL 4 lab, inside VTK")

include(${PROJECT_SOURCE_DIR}/cmake/LabLightCompiler.cmake)
# -Wpedantic is left out: VTK's macros are written `vtkTypeMacro(...);`, an extra `;` to it.
add_compile_options(-Wall -Wextra)
# A separate build (build/asan) runs the tests under AddressSanitizer and UBSan.
option(LABLIGHT_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(LABLIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (fuzz/, run by fuzz/run): clang only; all code gets the fuzzer's coverage.
option(LABLIGHT_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(LABLIGHT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LABLIGHT_FUZZ needs clang: CC=clang-14 CXX=clang++-14 cmake ... (fuzz/run does it)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(LabLightDependencies)
# Installed programs and Python modules find liblablight-* in the prefix's library folder.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# The library is three VTK modules, one folder each (VTK's packaging and wrapping expect
# modules): the OBJ import, the lab shading and the render contexts never include each other.
set(BUILD_SHARED_LIBS ON)
vtk_module_scan(
  MODULE_FILES
    ${PROJECT_SOURCE_DIR}/src/import/vtk.module
    ${PROJECT_SOURCE_DIR}/src/shading/vtk.module
    ${PROJECT_SOURCE_DIR}/src/context/vtk.module
  REQUEST_MODULES LabLight::Import LabLight::Shading LabLight::Context
  PROVIDES_MODULES lablight_modules ENABLE_TESTS OFF)
set(LABLIGHT_CMAKE_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/LabLight)
# Debian's VTK config carries absolute default destinations, which vtk_module_build
# refuses: every destination is given here, relative to the prefix.
vtk_module_build(MODULES ${lablight_modules} PACKAGE LabLight INSTALL_EXPORT LabLight
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  ARCHIVE_DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY_DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME_DESTINATION ${CMAKE_INSTALL_BINDIR}
  HEADERS_DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lablight
  CMAKE_DESTINATION ${LABLIGHT_CMAKE_DESTINATION}
  LICENSE_DESTINATION ${CMAKE_INSTALL_DATADIR}/licenses/lablight
  HIERARCHY_DESTINATION ${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/LabLight)
# The libraries' files keep lower-case names: liblablight-import.so, ...
foreach(part Import Shading Context)
  string(TOLOWER ${part} lower)
  set_target_properties(${part} PROPERTIES OUTPUT_NAME lablight-${lower})
endforeach()
include(LabLightPackage)
add_subdirectory(python)

add_subdirectory(src/app)
install(DIRECTORY data/scenes data/models data/volumes DESTINATION ${CMAKE_INSTALL_DATADIR}/lablight)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(LABLIGHT_BUILD_BENCHMARKS "Build the benchmarks (bench/)" ON)
if(LABLIGHT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(LABLIGHT_FUZZ)
  add_subdirectory(fuzz)
endif()
