# The plugin: the shading module, the same sources as the main build's, and the module of
# ParaView classes and XML that puts it in ParaView's representations and lights.
paraview_add_plugin(LabLight
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES LabLight::Shading LabLight::ParaView
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/../../src/shading/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Surface/vtk.module"
  XML_DOCUMENTATION OFF)
