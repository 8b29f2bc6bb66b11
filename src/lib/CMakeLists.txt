add_library(LabLight SHARED
  LabBackend.cxx
  LabGlewWithoutGlx.cxx
  LabOSMesa.cxx
  LabMapCache.cxx
  LabMappedFile.cxx
  LabMtl.cxx
  LabObjDiagnostics.cxx
  LabObjMesh.cxx
  LabObjParse.cxx
  LabOSMesaProcAddress.cxx
  LabReadFile.cxx
  LabTriangulate.cxx
  vtkLabEGLRenderWindow.cxx
  vtkLabHeadlessRenderWindow.cxx
  vtkLabOBJImporter.cxx
  vtkLabOSMesaRenderWindow.cxx)
add_library(LabLight::LabLight ALIAS LabLight)
target_include_directories(LabLight PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_include_directories(LabLight PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(LabLight
  PUBLIC ${VTK_LIBRARIES} tinyobjloader::tinyobjloader
  PRIVATE OpenGL::EGL X11::X11 ${CMAKE_DL_LIBS})
set_target_properties(LabLight PROPERTIES OUTPUT_NAME lablight VERSION ${PROJECT_VERSION})
vtk_module_autoinit(TARGETS LabLight MODULES ${VTK_LIBRARIES})
