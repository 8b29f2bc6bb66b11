# The render contexts: each headless window, and the lablight program on every backend.
lablight_add_test_program(test_render_window test_render_window.cxx)
lablight_add_backend_test(test_render_window)

# Run under Xvfb so that x is there too.
lablight_add_test_program(test_backends test_backends.cxx)
add_dependencies(test_backends lablight)
add_test(NAME test_backends COMMAND ${LABLIGHT_XVFB} $<TARGET_FILE:test_backends>)
set_tests_properties(test_backends PROPERTIES RESOURCE_LOCK xvfb)

lablight_sanitize_tests()
