# The plugin's tests, each a pvbatch script run through scripts/pvbatch (an X server of its
# own, the plugin from PV_PLUGIN_PATH): run by ctest in the chroot (scripts/ci-paraview).
set(lablight_pvbatch ${PROJECT_SOURCE_DIR}/../scripts/pvbatch)
foreach(test test_plugin_loads test_lab_surface test_reads_appended_data)
  add_test(NAME ${test} COMMAND ${lablight_pvbatch} ${CMAKE_CURRENT_SOURCE_DIR}/${test}.py ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${test} PROPERTIES TIMEOUT 600)
endforeach()
add_test(NAME test_ranks_agree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_ranks_agree.sh ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_ranks_agree PROPERTIES TIMEOUT 600)
