# The tests, grouped as src/ is: support/ (what they share), import/, shading/, context/,
# app/, package/ (the installed package and the Python module) and docs/ (the documentation).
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

# The sanitizer build (LABLIGHT_SANITIZE): every test gets the sanitizers' options, and
# each tests/ folder ends with lablight_sanitize_tests(). Leaks of Mesa, llvmpipe and VTK
# are suppressed (sanitizers/lsan.supp); ours are not. The OSMesa tests preload libOSMesa
# before the ASan runtime (and lablight's own OSMesa restart puts it first): ASan's check
# that it comes first is off, which is safe as libOSMesa defines no allocator.
if(LABLIGHT_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE lablight_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_filename_component(LABLIGHT_LIBASAN ${lablight_libasan} REALPATH)
  # allocator_may_return_null: a file's huge declared size must meet std::bad_alloc, as it
  # does without ASan, not ASan's own abort (the readers' tests check that it is caught).
  set(LABLIGHT_ASAN_OPTIONS
    verify_asan_link_order=0:abort_on_error=1:detect_leaks=1:check_initialization_order=1:allocator_may_return_null=1)
  # eglTerminate unloads Mesa's swrast_dri.so, whose globals held some of its blocks: LSan then
  # reports them, named after whatever is mapped there now. Preloaded, it stays (and is named).
  find_file(LABLIGHT_SWRAST_DRI swrast_dri.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri NO_DEFAULT_PATH)
  set(LABLIGHT_SANITIZER_ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:abort_on_error=1")
endif()
# lablight_sanitize_tests([PRELOAD test...]): the sanitizer options for every test of the
# calling folder (nothing unless LABLIGHT_SANITIZE). PRELOAD names tests whose first program
# is not built with ASan (python3, a shell script that builds and runs the embed example):
# they get the ASan runtime preloaded, and no leak check (python3 and the compilers' own leaks).
function(lablight_sanitize_tests)
  if(NOT LABLIGHT_SANITIZE)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "" "PRELOAD")
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test ${tests})
    get_test_property(${test} ENVIRONMENT environment)
    if(NOT environment)
      set(environment "")
    endif()
    set(options ${LABLIGHT_ASAN_OPTIONS})
    if(test IN_LIST arg_PRELOAD)
      string(REPLACE "detect_leaks=1" "detect_leaks=0" options ${options})
      if(environment MATCHES "LD_PRELOAD=")
        string(REPLACE "LD_PRELOAD=" "LD_PRELOAD=${LABLIGHT_LIBASAN}:" environment "${environment}")
      else()
        list(APPEND environment "LD_PRELOAD=${LABLIGHT_LIBASAN}")
      endif()
    elseif(LABLIGHT_SWRAST_DRI)
      if(environment MATCHES "LD_PRELOAD=")
        string(REGEX REPLACE "LD_PRELOAD=([^;]*)" "LD_PRELOAD=\\1:${LABLIGHT_SWRAST_DRI}" environment "${environment}")
      else()
        list(APPEND environment "LD_PRELOAD=${LABLIGHT_SWRAST_DRI}")
      endif()
    endif()
    list(APPEND environment "ASAN_OPTIONS=${options}" ${LABLIGHT_SANITIZER_ENVIRONMENT})
    set_tests_properties(${test} PROPERTIES ENVIRONMENT "${environment}")
  endforeach()
endfunction()

add_subdirectory(support)
add_subdirectory(import)
add_subdirectory(shading)
add_subdirectory(context)
add_subdirectory(app)
add_subdirectory(package)
add_subdirectory(docs)
