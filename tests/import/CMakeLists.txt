# vtkLabOBJImporter: the assimp corpus (packages.txt) and small files the tests write.
lablight_add_test_program(test_obj_corpus test_obj_corpus.cxx)
target_link_libraries(test_obj_corpus PRIVATE LabImportSummary)
add_test(NAME test_obj_corpus COMMAND test_obj_corpus)

lablight_add_test_program(test_obj_importer test_obj_importer.cxx)
target_link_libraries(test_obj_importer PRIVATE LabImportSummary)
add_test(NAME test_obj_importer COMMAND test_obj_importer)

lablight_add_test_program(test_obj_render test_obj_render.cxx)
target_link_libraries(test_obj_render PRIVATE LabImportSummary)
lablight_add_backend_test(test_obj_render)

# MTL's Ks and illum as their authors meant them, against the CPU reference.
lablight_add_test_program(test_mtl_meanings test_mtl_meanings.cxx)
target_link_libraries(test_mtl_meanings PRIVATE LabImportSummary LabFeatureScene)
target_include_directories(test_mtl_meanings PRIVATE ${PROJECT_SOURCE_DIR}/tests/shading)
lablight_add_backend_test(test_mtl_meanings)

# Polygons above the ear-clipping limit: a 100,000-corner comb's area and its pixels.
lablight_add_test_program(test_large_polygons test_large_polygons.cxx)
target_include_directories(test_large_polygons PRIVATE ${PROJECT_SOURCE_DIR}/src/import/private)
target_link_libraries(test_large_polygons PRIVATE LabImportSummary)
lablight_add_backend_test(test_large_polygons)

# The parser itself (its private headers), cut into chosen pieces.
lablight_add_test_program(test_obj_pieces test_obj_pieces.cxx)
target_include_directories(test_obj_pieces PRIVATE ${PROJECT_SOURCE_DIR}/src/import/private)
add_test(NAME test_obj_pieces COMMAND test_obj_pieces)

lablight_add_test_program(test_obj_numbers test_obj_numbers.cxx)
target_include_directories(test_obj_numbers PRIVATE ${PROJECT_SOURCE_DIR}/src/import/private)
add_test(NAME test_obj_numbers COMMAND test_obj_numbers)

lablight_add_test_program(test_obj_hostile test_obj_hostile.cxx)
target_link_libraries(test_obj_hostile PRIVATE LabImportSummary)
add_test(NAME test_obj_hostile COMMAND test_obj_hostile)

lablight_add_test_program(test_map_decoding test_map_decoding.cxx)
target_link_libraries(test_map_decoding PRIVATE LabImportSummary LabHostileImages)
add_test(NAME test_map_decoding COMMAND test_map_decoding)

# The texture root opened in one step (openat2), its walk for older kernels (a private header).
lablight_add_test_program(test_texture_root test_texture_root.cxx)
target_include_directories(test_texture_root PRIVATE ${PROJECT_SOURCE_DIR}/src/import/private)
target_link_libraries(test_texture_root PRIVATE LabImportSummary LabHostileImages)
add_test(NAME test_texture_root COMMAND test_texture_root)

# vtkLabSceneImporter's glTF materials under the lab shading, against the CPU reference.
lablight_add_test_program(test_gltf_materials test_gltf_materials.cxx)
target_link_libraries(test_gltf_materials PRIVATE LabFeatureScene)
lablight_add_backend_test(test_gltf_materials)

lablight_sanitize_tests()
