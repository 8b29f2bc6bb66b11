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

lablight_sanitize_tests()
