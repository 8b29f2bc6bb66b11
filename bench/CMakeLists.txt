# benchmarks: python3 bench/make_bench_obj.py build/bench/grid.obj && build/bin/bench_obj_import build/bench/grid.obj
add_executable(bench_obj_import bench_obj_import.cxx)
target_link_libraries(bench_obj_import PRIVATE LabLight benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_obj_import MODULES ${VTK_LIBRARIES})
