# Benchmarks (never timed tests): run from build/bin; see each file's first comment.
function(lablight_add_benchmark target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE LabLight benchmark::benchmark)
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
endfunction()

lablight_add_benchmark(bench_backends bench_backends.cxx)
