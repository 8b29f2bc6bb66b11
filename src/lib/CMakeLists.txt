add_library(LabLight SHARED
  LabBackend.cxx
  LabGlewWithoutGlx.cxx
  LabOSMesa.cxx
  LabOSMesaProcAddress.cxx
  vtkLabEGLRenderWindow.cxx
  vtkLabHeadlessRenderWindow.cxx
  vtkLabOSMesaRenderWindow.cxx)
add_library(LabLight::LabLight ALIAS LabLight)
target_include_directories(LabLight PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_include_directories(LabLight PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(LabLight
  PUBLIC ${VTK_LIBRARIES}
  PRIVATE OpenGL::EGL X11::X11 ${CMAKE_DL_LIBS})
set_target_properties(LabLight PROPERTIES OUTPUT_NAME lablight VERSION ${PROJECT_VERSION})
vtk_module_autoinit(TARGETS LabLight MODULES ${VTK_LIBRARIES})
