# The application's parts, apart from main(), so that tests can reach them.
add_library(LabLightApp STATIC
  LabOptions.cxx LabReference.cxx LabRender.cxx LabScene.cxx LabSceneBuilder.cxx LabViewer.cxx
  vtkLabInteractorStyle.cxx vtkLabOutputWindow.cxx)
target_include_directories(LabLightApp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(LabLightApp PUBLIC LabLight::LabLight ${VTK_LIBRARIES} PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(LabLightApp PRIVATE LABLIGHT_VERSION="${PROJECT_VERSION}")

add_executable(lablight main.cxx)
target_link_libraries(lablight PRIVATE LabLightApp)
target_compile_definitions(lablight PRIVATE LABLIGHT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
vtk_module_autoinit(TARGETS lablight MODULES ${VTK_LIBRARIES})
install(TARGETS lablight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
