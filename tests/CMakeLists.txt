find_program(XVFB_RUN xvfb-run REQUIRED)
# xvfb-run -a races when two start at once, so every test under it takes this lock.
set(LABLIGHT_XVFB ${XVFB_RUN} -a -s "-screen 0 1920x1080x24")

add_library(LabTestSupport STATIC LabTestSupport.cxx LabProcess.cxx)
target_link_libraries(LabTestSupport PUBLIC LabLight::LabLight ${VTK_LIBRARIES} GTest::gtest GTest::gtest_main)
target_compile_definitions(LabTestSupport PUBLIC
  LABLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LABLIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")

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

lablight_add_test_program(test_render_window test_render_window.cxx)
lablight_add_backend_test(test_render_window)

# The lablight program on every backend, run under Xvfb so that x is there too.
lablight_add_test_program(test_backends test_backends.cxx)
add_dependencies(test_backends lablight)
add_test(NAME test_backends COMMAND ${LABLIGHT_XVFB} $<TARGET_FILE:test_backends>)
set_tests_properties(test_backends PROPERTIES RESOURCE_LOCK xvfb)

lablight_add_test_program(test_scene test_scene.cxx)
target_link_libraries(test_scene PRIVATE LabLightApp)
add_test(NAME test_scene COMMAND test_scene)

lablight_add_test_program(test_lab_lighting test_lab_lighting.cxx LabLightingReference.cxx
  LabCheckerTexture.cxx)
target_link_libraries(test_lab_lighting PRIVATE glm::glm)
lablight_add_backend_test(test_lab_lighting)

# vtkLabOBJImporter: the assimp corpus (packages.txt) and small files the tests write.
add_library(LabImportSummary STATIC LabImportSummary.cxx)
target_link_libraries(LabImportSummary PUBLIC LabTestSupport)
lablight_add_test_program(test_obj_corpus test_obj_corpus.cxx)
target_link_libraries(test_obj_corpus PRIVATE LabImportSummary)
add_test(NAME test_obj_corpus COMMAND test_obj_corpus)
lablight_add_test_program(test_obj_importer test_obj_importer.cxx)
target_link_libraries(test_obj_importer PRIVATE LabImportSummary)
add_test(NAME test_obj_importer COMMAND test_obj_importer)
lablight_add_test_program(test_obj_render test_obj_render.cxx)
target_link_libraries(test_obj_render PRIVATE LabImportSummary)
lablight_add_backend_test(test_obj_render)
lablight_add_test_program(test_lablight_import test_lablight_import.cxx)
add_dependencies(test_lablight_import lablight)
add_test(NAME test_lablight_import COMMAND test_lablight_import)

lablight_add_test_program(test_lab_presets test_lab_presets.cxx)
add_test(NAME test_lab_presets COMMAND test_lab_presets)

lablight_add_test_program(test_lab_figures test_lab_figures.cxx LabCheckerTexture.cxx)
target_link_libraries(test_lab_figures PRIVATE glm::glm)
lablight_add_backend_test(test_lab_figures)

lablight_add_test_program(test_lablight_app test_lablight_app.cxx)
add_dependencies(test_lablight_app lablight)
add_test(NAME test_lablight_app COMMAND test_lablight_app)

# Every scene in data/scenes renders headless and matches its baseline (lablight --reference;
# a missing baseline is written there and the test fails until it is looked at and kept).
file(GLOB lablight_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenes/*.json)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/tests/out/scenes)
foreach(scene ${lablight_scenes})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME scene.${name} COMMAND lablight ${scene} --backend egl --resolution 640,360
    --output ${PROJECT_BINARY_DIR}/tests/out/scenes/${name}.png
    --reference ${CMAKE_CURRENT_SOURCE_DIR}/baselines/scenes/${name}.png)
  set_tests_properties(scene.${name} PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()

# The interactive keys, on an X window under Xvfb.
lablight_add_test_program(test_viewer_keys test_viewer_keys.cxx)
target_link_libraries(test_viewer_keys PRIVATE LabLightApp)
add_test(NAME test_viewer_keys COMMAND ${LABLIGHT_XVFB} $<TARGET_FILE:test_viewer_keys>)
set_tests_properties(test_viewer_keys PROPERTIES RESOURCE_LOCK xvfb)

# The Python module from the build tree, on the two headless backends, DISPLAY unset.
foreach(backend egl osmesa)
  set(environment PYTHONPATH=${PROJECT_BINARY_DIR}/${LABLIGHT_PYTHON_DESTINATION}
    LABLIGHT_TEST_BACKEND=${backend})
  if(backend STREQUAL "osmesa")
    list(APPEND environment LD_PRELOAD=libOSMesa.so.8)
  endif()
  add_test(NAME test_python.${backend}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_python.py ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(test_python.${backend} PROPERTIES
    ENVIRONMENT "${environment}" ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()

# cmake --install into a staging folder, examples/embed built and run against it (its own
# CMake project, outside this build), and the staged Python module tested.
add_test(NAME test_embed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_embed.sh ${PROJECT_SOURCE_DIR}
  ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/embed ${Python3_EXECUTABLE} ${LABLIGHT_PYTHON_DESTINATION})

lablight_add_test_program(test_scene_builder test_scene_builder.cxx)
target_link_libraries(test_scene_builder PRIVATE LabLightApp)
add_test(NAME test_scene_builder COMMAND test_scene_builder)
set_tests_properties(test_scene_builder PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

lablight_add_test_program(test_attached_shading test_attached_shading.cxx LabCheckerTexture.cxx)
target_link_libraries(test_attached_shading PRIVATE glm::glm)
lablight_add_backend_test(test_attached_shading)
