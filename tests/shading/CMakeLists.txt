# The lab shading: sampled pixels against the CPU reference, the figures against baselines,
# the attenuation table, and the shading attached through a vtkShaderProperty.
lablight_add_test_program(test_lab_lighting test_lab_lighting.cxx)
target_link_libraries(test_lab_lighting PRIVATE LabLightingReference)
lablight_add_backend_test(test_lab_lighting)

lablight_add_test_program(test_lab_presets test_lab_presets.cxx)
add_test(NAME test_lab_presets COMMAND test_lab_presets)

lablight_add_test_program(test_lab_figures test_lab_figures.cxx)
target_link_libraries(test_lab_figures PRIVATE LabLightingReference LabLightApp) # lablight's --reference
lablight_add_backend_test(test_lab_figures)

lablight_add_test_program(test_attached_shading test_attached_shading.cxx)
target_link_libraries(test_attached_shading PRIVATE LabLightingReference)
lablight_add_backend_test(test_attached_shading)

# The conformance suite: VTK's rendering features under the lab's shading, against VTK's own.
add_library(LabFeatureScene STATIC LabFeatureScene.cxx)
target_include_directories(LabFeatureScene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}) # the glTF tests (tests/import) use it too
target_link_libraries(LabFeatureScene PUBLIC LabLightingReference LabTestSupport LabLight::Shading GTest::gtest)
foreach(suite test_vtk_features test_vtk_passes test_beyond_lab)
  lablight_add_test_program(${suite} ${suite}.cxx)
  target_link_libraries(${suite} PRIVATE LabFeatureScene)
  lablight_add_backend_test(${suite})
endforeach()

# Many point lights: the culling bound, the tiles (their private header), lab8 under 256 lights.
lablight_add_test_program(test_many_lights test_many_lights.cxx)
target_link_libraries(test_many_lights PRIVATE LabLightingReference LabLightApp)
target_include_directories(test_many_lights PRIVATE ${PROJECT_SOURCE_DIR}/src/shading/private)
lablight_add_backend_test(test_many_lights)

# The cut-outs' discard only where a map can cut out (their private header).
lablight_add_test_program(test_cutouts test_cutouts.cxx)
target_link_libraries(test_cutouts PRIVATE LabLightingReference) # the checker texture
target_include_directories(test_cutouts PRIVATE ${PROJECT_SOURCE_DIR}/src/shading/private)
lablight_add_backend_test(test_cutouts)

# The lab's shadows against ray-cast visibility, and the maps' life (their private header).
lablight_add_test_program(test_shadows test_shadows.cxx)
target_link_libraries(test_shadows PRIVATE LabFeatureScene)
target_include_directories(test_shadows PRIVATE ${PROJECT_SOURCE_DIR}/src/shading/private)
lablight_add_backend_test(test_shadows)

# Every shader variant the conformance suite and the shadows draw, each replacement checked
# (on one backend: the shaders are VTK's, whatever the backend).
lablight_add_test_program(test_replacements test_replacements.cxx test_vtk_features.cxx test_vtk_passes.cxx
  test_beyond_lab.cxx test_attached_shading.cxx test_shadows.cxx)
target_link_libraries(test_replacements PRIVATE LabFeatureScene)
target_include_directories(test_replacements PRIVATE ${PROJECT_SOURCE_DIR}/src/shading/private)
add_test(NAME test_replacements.egl COMMAND test_replacements)
set_tests_properties(test_replacements.egl PROPERTIES
  ENVIRONMENT "LABLIGHT_TEST_BACKEND=egl" ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

lablight_sanitize_tests()
