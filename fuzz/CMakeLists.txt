# libFuzzer targets (LABLIGHT_FUZZ=ON, clang): the top CMakeLists builds all the project's
# code with -fsanitize=fuzzer-no-link,address,undefined; here each target links libFuzzer's main.
# Run them with fuzz/run (it configures build-fuzz, seeds the corpora and prints the figures).
function(lablight_add_fuzzer target)
  add_executable(${target} ${ARGN})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
endfunction()

# The importer's private headers (parser, MTL reading) and their tinyobjloader: the
# functions are exported by liblablight-import, only their headers are not installed.
set(lablight_import_private ${PROJECT_SOURCE_DIR}/src/import/private)

lablight_add_fuzzer(fuzz_obj fuzz_obj.cxx)
target_include_directories(fuzz_obj PRIVATE ${lablight_import_private})
target_link_libraries(fuzz_obj PRIVATE LabLight::Import)

lablight_add_fuzzer(fuzz_mtl fuzz_mtl.cxx)
target_include_directories(fuzz_mtl PRIVATE ${lablight_import_private})
target_link_libraries(fuzz_mtl PRIVATE LabLight::Import tinyobjloader::tinyobjloader)

lablight_add_fuzzer(fuzz_texture fuzz_texture.cxx)
target_link_libraries(fuzz_texture PRIVATE LabLight::Import ${VTK_LIBRARIES})

lablight_add_fuzzer(fuzz_scene fuzz_scene.cxx)
target_link_libraries(fuzz_scene PRIVATE LabLightApp)

lablight_add_fuzzer(fuzz_gltf fuzz_gltf.cxx)
target_link_libraries(fuzz_gltf PRIVATE LabLight::Import)

add_custom_target(fuzzers DEPENDS fuzz_obj fuzz_mtl fuzz_texture fuzz_scene fuzz_gltf)
