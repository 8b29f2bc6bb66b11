# Benchmarks (never timed tests): run from build/bin; see each file's first comment.
find_package(benchmark REQUIRED)
function(lablight_add_benchmark target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE LabLight::Import LabLight::Shading LabLight::Context ${VTK_LIBRARIES} benchmark::benchmark)
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
endfunction()

lablight_add_benchmark(bench_backends bench_backends.cxx)

# python3 bench/make_bench_obj.py build/bench/grid.obj && build/bin/bench_obj_import build/bench/grid.obj
lablight_add_benchmark(bench_obj_import bench_obj_import.cxx)

# run with DISPLAY unset; it renders on EGL
lablight_add_benchmark(bench_lab_shading bench_lab_shading.cxx)
lablight_add_benchmark(bench_beyond_lab bench_beyond_lab.cxx)

# No growth (RSS over 5000 frames and 500 imports): env -u DISPLAY build/bin/bench_memory
lablight_add_benchmark(bench_memory bench_memory.cxx)
target_link_libraries(bench_memory PRIVATE LabLightApp)
target_compile_definitions(bench_memory PRIVATE LABLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The lab8 scene under 1 to 256 point lights, culled and not (see its first comment)
lablight_add_benchmark(bench_many_lights bench_many_lights.cxx)
target_link_libraries(bench_many_lights PRIVATE LabLightApp)
target_compile_definitions(bench_many_lights PRIVATE LABLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
