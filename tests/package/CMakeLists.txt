# The Python module from the build tree, on the two headless backends, DISPLAY unset, with
# vtk imported first (test_python.BACKEND) and lablight first (test_python.BACKEND.lablight_first).
foreach(backend egl osmesa)
  set(environment PYTHONPATH=${PROJECT_BINARY_DIR}/${LABLIGHT_PYTHON_DESTINATION}
    LABLIGHT_TEST_BACKEND=${backend})
  if(backend STREQUAL "osmesa")
    list(APPEND environment LD_PRELOAD=libOSMesa.so.8)
  endif()
  foreach(first vtk lablight)
    set(name test_python.${backend})
    if(first STREQUAL "lablight")
      string(APPEND name .lablight_first)
    endif()
    add_test(NAME ${name}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_python.py ${PROJECT_BINARY_DIR}/tests)
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT "${environment};LABLIGHT_TEST_IMPORT=${first}" ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
  endforeach()
endforeach()

# lablight.testing on the build tree: it runs the build's lablight (bin/ beside lib/).
add_test(NAME test_python_testing COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_python_testing.py
  ${PROJECT_BINARY_DIR}/tests/out)
set_tests_properties(test_python_testing PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/${LABLIGHT_PYTHON_DESTINATION}" ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# cmake --install into a staging folder, examples/embed built and run against it (its own
# CMake project, outside this build), and the staged Python module tested.
add_test(NAME test_embed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_embed.sh ${PROJECT_SOURCE_DIR}
  ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/tests/embed ${Python3_EXECUTABLE} ${LABLIGHT_PYTHON_DESTINATION})

# lablight_add_image_test (cmake/LabLightTesting.cmake) in examples/image-test, against the
# staged package alone: its tests pass on their baseline and fail on another; and the staged
# lablight.testing.
add_test(NAME test_image_helper COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_image_helper.sh ${PROJECT_SOURCE_DIR}
  ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/tests/image-helper ${Python3_EXECUTABLE} ${LABLIGHT_PYTHON_DESTINATION})

# python3, the embed example and the shell scripts are not built with ASan: they load its runtime first.
lablight_sanitize_tests(PRELOAD test_python.egl test_python.osmesa test_python.egl.lablight_first
  test_python.osmesa.lablight_first test_python_testing test_embed test_image_helper)
