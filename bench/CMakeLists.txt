# Benchmarks (never timed tests): run from build/bin; see each file's first comment.
find_package(benchmark REQUIRED)
function(lablight_add_benchmark target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE LabLight::Import LabLight::Shading LabLight::Context ${VTK_LIBRARIES} benchmark::benchmark)
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
endfunction()

lablight_add_benchmark(bench_backends bench_backends.cxx)

# bench/import_curve.sh (the curve), or python3 bench/make_bench_obj.py build/bench/grid.obj && build/bin/bench_obj_import build/bench/grid.obj
lablight_add_benchmark(bench_obj_import bench_obj_import.cxx)

# run with DISPLAY unset; it renders on EGL
lablight_add_benchmark(bench_lab_shading bench_lab_shading.cxx)
lablight_add_benchmark(bench_beyond_lab bench_beyond_lab.cxx)
lablight_add_benchmark(bench_shading_scale bench_shading_scale.cxx)

# No growth (RSS over 5000 frames and 500 imports): env -u DISPLAY build/bin/bench_memory
lablight_add_benchmark(bench_memory bench_memory.cxx)
target_link_libraries(bench_memory PRIVATE LabLightApp)
target_compile_definitions(bench_memory PRIVATE LABLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The lab8 scene under 1 to 256 point lights, culled and not (see its first comment)
lablight_add_benchmark(bench_many_lights bench_many_lights.cxx)
target_link_libraries(bench_many_lights PRIVATE LabLightApp)
target_compile_definitions(bench_many_lights PRIVATE LABLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The shadows' cost on lab8 (see its first comment)
lablight_add_benchmark(bench_shadows bench_shadows.cxx)
target_link_libraries(bench_shadows PRIVATE LabLightApp)
target_compile_definitions(bench_shadows PRIVATE LABLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Frame time against copies, instanced and per actor: env -u DISPLAY build/bin/bench_scatter
lablight_add_benchmark(bench_scatter bench_scatter.cxx)
target_link_libraries(bench_scatter PRIVATE LabLightApp)
target_compile_definitions(bench_scatter PRIVATE LABLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The viewer's frames through an orbit, reduced against full (see its first comment)
lablight_add_benchmark(bench_interaction bench_interaction.cxx)
target_link_libraries(bench_interaction PRIVATE LabLightApp)
target_compile_definitions(bench_interaction PRIVATE LABLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench/run --smoke: every benchmark with tiny sizes, and its report, so that the code stays
# alive; the report must hold each comparison and curve (not a timed test).
add_test(NAME bench.smoke COMMAND bash -c "'${PROJECT_SOURCE_DIR}/bench/run' --smoke '${PROJECT_BINARY_DIR}' && grep -q '^## triangles' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md' && grep -q '^## shading at two resolutions' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md' && grep -q '^## whole process: vtu' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md' && grep -q '^## shadows on lab8' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md' && grep -q '^## shadowed lights' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md' && grep -q '^## copies$' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md' && grep -q '^## copies, whole process' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md' && grep -q '^## import$' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md' && grep -q '^## point lights (small lamps' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md' && grep -q '^## whole process: obj' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md' && grep -q '^## interaction: an orbit' '${PROJECT_BINARY_DIR}/bench/smoke/summary.md'")
set_tests_properties(bench.smoke PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:" RESOURCE_LOCK xvfb)

# The import curve's smoke run (tiny files, untimed): its CSV is checked, not its times.
add_test(NAME bench_import_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/import_curve.sh --smoke
  ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(bench_import_smoke PROPERTIES LABELS bench-smoke
  ENVIRONMENT "LABLIGHT_BIN=$<TARGET_FILE_DIR:bench_obj_import>")
