# The application: scene files, the command line, importing through lablight, the scene
# builder, the viewer's keys, and every scene of data/scenes against its baseline.
lablight_add_test_program(test_scene test_scene.cxx)
target_link_libraries(test_scene PRIVATE LabLightApp)
add_test(NAME test_scene COMMAND test_scene)

# The --reference metrics and the difference heat map on constructed image pairs.
lablight_add_test_program(test_reference_metrics test_reference_metrics.cxx)
target_link_libraries(test_reference_metrics PRIVATE LabLightApp)
add_test(NAME test_reference_metrics COMMAND test_reference_metrics)

lablight_add_test_program(test_lablight_import test_lablight_import.cxx)
add_dependencies(test_lablight_import lablight)
add_test(NAME test_lablight_import COMMAND test_lablight_import)

lablight_add_test_program(test_lablight_app test_lablight_app.cxx)
add_dependencies(test_lablight_app lablight)
add_test(NAME test_lablight_app COMMAND test_lablight_app)

# Hostile images in and out: maps, baselines and the output PNG.
lablight_add_test_program(test_lablight_images test_lablight_images.cxx)
target_link_libraries(test_lablight_images PRIVATE LabHostileImages)
add_dependencies(test_lablight_images lablight)
add_test(NAME test_lablight_images COMMAND test_lablight_images)

# Data files: every format written by VTK's writers, real files of assimp-testmodels, bad ones.
lablight_add_test_program(test_data_files test_data_files.cxx)
target_link_libraries(test_data_files PRIVATE LabLightApp)
add_dependencies(test_data_files lablight)
add_test(NAME test_data_files COMMAND test_data_files)
set_tests_properties(test_data_files PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# Real files from Debian packages (mayavi2's data, Stellarium's scenery), fetched into a cache
# by a fixture; none is committed.
set(LABLIGHT_TEST_DATA ${PROJECT_BINARY_DIR}/test-data CACHE PATH "Where scripts/fetch-test-data caches real files")
add_test(NAME fetch_test_data COMMAND ${PROJECT_SOURCE_DIR}/scripts/fetch-test-data ${LABLIGHT_TEST_DATA})
set_tests_properties(fetch_test_data PROPERTIES FIXTURES_SETUP real_data TIMEOUT 300)
lablight_add_test_program(test_real_data test_real_data.cxx)
target_link_libraries(test_real_data PRIVATE LabLightApp)
target_compile_definitions(test_real_data PRIVATE LABLIGHT_TEST_DATA="${LABLIGHT_TEST_DATA}")
add_dependencies(test_real_data lablight)
add_test(NAME test_real_data COMMAND test_real_data)
set_tests_properties(test_real_data PROPERTIES FIXTURES_REQUIRED real_data ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# Stellarium's Sterngarten (stellarium-data, optional: skipped where it could not be fetched).
lablight_add_test_program(test_real_scenery test_real_scenery.cxx)
target_link_libraries(test_real_scenery PRIVATE LabLightApp)
target_compile_definitions(test_real_scenery PRIVATE LABLIGHT_TEST_DATA="${LABLIGHT_TEST_DATA}")
lablight_add_backend_test(test_real_scenery)
foreach(backend egl osmesa x)
  set_tests_properties(test_real_scenery.${backend} PROPERTIES FIXTURES_REQUIRED real_data)
endforeach()

# Colouring by an array against the CPU reference, with tests/shading's feature scene.
lablight_add_test_program(test_data_colouring test_data_colouring.cxx)
target_include_directories(test_data_colouring PRIVATE ${PROJECT_SOURCE_DIR}/tests/shading)
target_link_libraries(test_data_colouring PRIVATE LabLightApp LabFeatureScene)
lablight_add_backend_test(test_data_colouring)

lablight_add_test_program(test_scene_builder test_scene_builder.cxx)
target_link_libraries(test_scene_builder PRIVATE LabLightApp LabLightingReference)
add_test(NAME test_scene_builder COMMAND test_scene_builder)
set_tests_properties(test_scene_builder PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# A scatter drawn as instances against one actor per copy, on every backend.
lablight_add_test_program(test_instanced_copies test_instanced_copies.cxx)
target_link_libraries(test_instanced_copies PRIVATE LabLightApp)
lablight_add_backend_test(test_instanced_copies)

# The interactive keys, on an X window under Xvfb.
lablight_add_test_program(test_viewer_keys test_viewer_keys.cxx)
target_link_libraries(test_viewer_keys PRIVATE LabLightApp)
add_test(NAME test_viewer_keys COMMAND ${LABLIGHT_XVFB} $<TARGET_FILE:test_viewer_keys>)
set_tests_properties(test_viewer_keys PROPERTIES RESOURCE_LOCK xvfb)

# Every scene in data/scenes renders headless and matches its baseline, through the helper
# that the package installs (cmake/LabLightTesting.cmake): scene.NAME.egl, .osmesa and .x.
include(LabLightTesting)
set(LABLIGHT_EXECUTABLE $<TARGET_FILE:lablight>)
file(GLOB lablight_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenes/*.json)
foreach(scene ${lablight_scenes})
  get_filename_component(name ${scene} NAME_WE)
  lablight_add_image_test(NAME scene.${name} SCENE ${scene}
    BASELINE ${PROJECT_SOURCE_DIR}/tests/baselines/scenes/${name}.png BACKENDS egl osmesa x OPTIONS --resolution 640,360)
endforeach()
# lab8 with every light casting shadows (its directional light and both point lights).
lablight_add_image_test(NAME scene.lab8-shadows SCENE ${PROJECT_SOURCE_DIR}/data/scenes/lab8.json
  BASELINE ${PROJECT_SOURCE_DIR}/tests/baselines/scenes/lab8-shadows.png BACKENDS egl osmesa x
  OPTIONS --resolution 640,360 --shadows)

# The batch runner on a stand-in program: crash, timeout (the process group killed), -j.
lablight_add_test_program(test_batch_run test_batch_run.cxx)
target_link_libraries(test_batch_run PRIVATE LabLightApp)
add_test(NAME test_batch_run COMMAND test_batch_run)

# lablight --batch: statuses, exit codes, the three reports, --update-baselines, bad manifests.
add_test(NAME test_batch COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_batch.py
  $<TARGET_FILE:lablight> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/out)
set_tests_properties(test_batch PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# Mutated OBJ, MTL, scene, PNG and JPEG files never crash or hang lablight: a fixed smoke set
# (seed 1) here; the long mode by hand: tests/app/mutation.py build/bin/lablight --seconds 600
add_test(NAME test_mutation COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutation.py
  $<TARGET_FILE:lablight> --smoke --out ${PROJECT_BINARY_DIR}/tests/out/mutation)
set_tests_properties(test_mutation PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:" TIMEOUT 900)

# Tab completion and the man page against the program's --help and messages.
add_test(NAME test_completion COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_completion.py
  $<TARGET_FILE:lablight> ${PROJECT_SOURCE_DIR}/src/app/doc/lablight.bash-completion
  ${PROJECT_BINARY_DIR}/src/app/lablight.1)

# The batch report's index.html in headless Chromium: images loaded, failures first, no network.
add_test(NAME test_report_browser COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_report_browser.py
  $<TARGET_FILE:lablight> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/out)

# Interactive frames while the camera moves, the still frame as --output's (docs/interaction.md).
lablight_add_test_program(test_interactive_frames test_interactive_frames.cxx)
target_link_libraries(test_interactive_frames PRIVATE LabLightApp)
add_dependencies(test_interactive_frames lablight)
add_test(NAME test_interactive_frames COMMAND ${LABLIGHT_XVFB} $<TARGET_FILE:test_interactive_frames>)
set_tests_properties(test_interactive_frames PROPERTIES RESOURCE_LOCK xvfb)

lablight_sanitize_tests()

