# The tests, grouped as src/ is: support/ (what they share), import/, shading/, context/,
# app/, and package/ (the installed package and the Python module).
find_package(GTest REQUIRED)
find_program(XVFB_RUN xvfb-run REQUIRED)
# xvfb-run -a races when two start at once, so every test under it takes this lock.
set(LABLIGHT_XVFB ${XVFB_RUN} -a -s "-screen 0 1920x1080x24")

# A gtest program linked with the test support.
function(lablight_add_test_program target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE LabTestSupport)
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
endfunction()

# Registers a rendering test once per backend: egl and osmesa with DISPLAY unset (OSMesa
# preloaded, as lablight's own restart does), x under Xvfb.
function(lablight_add_backend_test target)
  add_test(NAME ${target}.egl COMMAND ${target})
  set_tests_properties(${target}.egl PROPERTIES
    ENVIRONMENT "LABLIGHT_TEST_BACKEND=egl" ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
  add_test(NAME ${target}.osmesa COMMAND ${target})
  set_tests_properties(${target}.osmesa PROPERTIES
    ENVIRONMENT "LABLIGHT_TEST_BACKEND=osmesa;LD_PRELOAD=libOSMesa.so.8"
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
  add_test(NAME ${target}.x COMMAND ${LABLIGHT_XVFB} $<TARGET_FILE:${target}>)
  set_tests_properties(${target}.x PROPERTIES
    ENVIRONMENT "LABLIGHT_TEST_BACKEND=x" RESOURCE_LOCK xvfb)
endfunction()

add_subdirectory(support)
add_subdirectory(import)
add_subdirectory(shading)
add_subdirectory(context)
add_subdirectory(app)
add_subdirectory(package)
