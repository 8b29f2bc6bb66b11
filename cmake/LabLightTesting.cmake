# Image regression tests with lablight, for any CMake project's CTest (installed with the
# package: find_package(LabLight) then include(LabLightTesting)).
#
#   lablight_add_image_test(NAME n SCENE s.json BASELINE b.png [METRIC vtk|ssim|pixels]
#     [THRESHOLD t] [TOLERANCE n] [BACKENDS egl osmesa x] [OPTIONS lablight options...])
#
# adds one test a backend, NAME.BACKEND (default: egl), that renders SCENE (relative to the
# calling folder) headless and compares it with BASELINE: lablight --reference, so a
# mismatch fails the test and writes the render and its heat map beside
# CMAKE_CURRENT_BINARY_DIR/NAME.BACKEND.png, and a missing baseline is written there and
# the test fails until it is looked at and kept. egl and osmesa run with DISPLAY unset; x
# runs under xvfb-run when it is installed, else on the DISPLAY there is.
# LABLIGHT_EXECUTABLE is the lablight to run (the package's config sets it).
function(lablight_add_image_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;SCENE;BASELINE;METRIC;THRESHOLD;TOLERANCE" "BACKENDS;OPTIONS")
  foreach(required NAME SCENE BASELINE)
    if(NOT arg_${required})
      message(FATAL_ERROR "lablight_add_image_test: ${required} is required")
    endif()
  endforeach()
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "lablight_add_image_test(${arg_NAME}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT LABLIGHT_EXECUTABLE)
    message(FATAL_ERROR "lablight_add_image_test: LABLIGHT_EXECUTABLE is not set (find_package(LabLight) sets it)")
  endif()
  if(NOT arg_BACKENDS)
    set(arg_BACKENDS egl)
  endif()
  get_filename_component(scene ${arg_SCENE} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  get_filename_component(baseline ${arg_BASELINE} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  # The test's own settings come after OPTIONS: a repeated lablight option takes its last value.
  set(compare --reference ${baseline})
  foreach(setting METRIC THRESHOLD TOLERANCE)
    if(DEFINED arg_${setting})
      string(TOLOWER ${setting} option)
      list(APPEND compare --reference-${option} ${arg_${setting}})
    endif()
  endforeach()
  find_program(LABLIGHT_XVFB_RUN xvfb-run)
  foreach(backend ${arg_BACKENDS})
    if(NOT backend MATCHES "^(egl|osmesa|x)$")
      message(FATAL_ERROR "lablight_add_image_test(${arg_NAME}): unknown backend '${backend}' (egl, osmesa or x)")
    endif()
    set(command ${LABLIGHT_EXECUTABLE} ${scene} ${arg_OPTIONS} --backend ${backend}
      --output ${CMAKE_CURRENT_BINARY_DIR}/${arg_NAME}.${backend}.png ${compare})
    if(backend STREQUAL "x" AND LABLIGHT_XVFB_RUN)
      # xvfb-run -a races when two start at once: the tests under it take one lock.
      add_test(NAME ${arg_NAME}.${backend} COMMAND ${LABLIGHT_XVFB_RUN} -a -s "-screen 0 1920x1080x24" ${command})
      set_tests_properties(${arg_NAME}.${backend} PROPERTIES RESOURCE_LOCK xvfb)
    else()
      add_test(NAME ${arg_NAME}.${backend} COMMAND ${command})
    endif()
    if(NOT backend STREQUAL "x")
      set_tests_properties(${arg_NAME}.${backend} PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
    endif()
  endforeach()
endfunction()
