# The lab shading: sampled pixels against the CPU reference, the figures against baselines,
# the attenuation table, and the shading attached through a vtkShaderProperty.
lablight_add_test_program(test_lab_lighting test_lab_lighting.cxx)
target_link_libraries(test_lab_lighting PRIVATE LabLightingReference)
lablight_add_backend_test(test_lab_lighting)

lablight_add_test_program(test_lab_presets test_lab_presets.cxx)
add_test(NAME test_lab_presets COMMAND test_lab_presets)

lablight_add_test_program(test_lab_figures test_lab_figures.cxx)
target_link_libraries(test_lab_figures PRIVATE LabLightingReference)
lablight_add_backend_test(test_lab_figures)

lablight_add_test_program(test_attached_shading test_attached_shading.cxx)
target_link_libraries(test_attached_shading PRIVATE LabLightingReference)
lablight_add_backend_test(test_attached_shading)

lablight_sanitize_tests()
