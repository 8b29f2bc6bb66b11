# benchmarks: build/bin/bench_lab_shading (run with DISPLAY unset; it renders on EGL)
add_executable(bench_lab_shading bench_lab_shading.cxx)
target_link_libraries(bench_lab_shading PRIVATE LabLight benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_lab_shading MODULES ${VTK_LIBRARIES})
