add_executable(lablight main.cxx LabOptions.cxx LabRender.cxx)
target_link_libraries(lablight PRIVATE LabLight CLI11::CLI11)
target_compile_definitions(lablight PRIVATE LABLIGHT_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS lablight MODULES ${VTK_LIBRARIES})
