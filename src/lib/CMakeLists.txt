# The lab's GLSL, embedded as C strings so that a shader edit needs no C++ change.
set(lablight_shader_sources)
foreach(shader LabLightingDec LabLightingImpl)
  vtk_encode_string(INPUT ${PROJECT_SOURCE_DIR}/shaders/${shader}.glsl
    HEADER_OUTPUT header SOURCE_OUTPUT source)
  list(APPEND lablight_shader_sources ${source})
endforeach()

add_library(LabLight SHARED
  LabAttenuation.cxx
  LabBackend.cxx
  LabGlewWithoutGlx.cxx
  LabLightRig.cxx
  LabLights.cxx
  LabOSMesa.cxx
  LabMapCache.cxx
  LabMappedFile.cxx
  LabMtl.cxx
  LabObjDiagnostics.cxx
  LabObjMesh.cxx
  LabObjCount.cxx
  LabObjParse.cxx
  LabObjPiece.cxx
  LabOSMesaProcAddress.cxx
  LabReadFile.cxx
  LabShaderCode.cxx
  LabShading.cxx
  LabShadingModel.cxx
  LabTriangulate.cxx
  vtkLabEGLRenderWindow.cxx
  vtkLabHeadlessRenderWindow.cxx
  vtkLabLight.cxx
  vtkLabOBJImporter.cxx
  vtkLabOSMesaRenderWindow.cxx
  vtkLabPolyDataMapper.cxx
  ${lablight_shader_sources})
add_library(LabLight::LabLight ALIAS LabLight)
target_include_directories(LabLight PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_include_directories(LabLight PRIVATE ${OSMESA_INCLUDE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(LabLight
  PUBLIC ${VTK_LIBRARIES} tinyobjloader::tinyobjloader
  PRIVATE OpenGL::EGL X11::X11 ${CMAKE_DL_LIBS})
set_target_properties(LabLight PROPERTIES OUTPUT_NAME lablight VERSION ${PROJECT_VERSION})
vtk_module_autoinit(TARGETS LabLight MODULES ${VTK_LIBRARIES})
