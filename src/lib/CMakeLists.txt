# The lab's GLSL, embedded as C strings so that a shader edit needs no C++ change.
set(lablight_shader_sources)
foreach(shader LabLightingDec LabLightingImpl)
  vtk_encode_string(INPUT ${PROJECT_SOURCE_DIR}/shaders/${shader}.glsl
    HEADER_OUTPUT header SOURCE_OUTPUT source)
  list(APPEND lablight_shader_sources ${source})
endforeach()

set(lablight_sources
  LabAttachedShading.cxx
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
  LabSnapshot.cxx
  LabTriangulate.cxx
  vtkLabEGLRenderWindow.cxx
  vtkLabHeadlessRenderWindow.cxx
  vtkLabLight.cxx
  vtkLabOBJImporter.cxx
  vtkLabOSMesaRenderWindow.cxx
  vtkLabPolyDataMapper.cxx
  vtkLabShading.cxx
  ${lablight_shader_sources})
# The VTK classes, wrapped for Python.
set(lablight_classes_headers
  vtkLabEGLRenderWindow.h
  vtkLabHeadlessRenderWindow.h
  vtkLabLight.h
  vtkLabOBJImporter.h
  vtkLabOSMesaRenderWindow.h
  vtkLabPolyDataMapper.h
  vtkLabShading.h)
# Installed for C++ users: the lablight:: functions and what the class headers include.
set(lablight_nowrap_headers
  LabAttenuation.h
  LabBackend.h
  LabGlewWithoutGlx.h
  LabLightRig.h
  LabLights.h
  LabObjPart.h
  LabOSMesa.h
  LabShaderCode.h
  LabShading.h
  LabShadingModel.h
  LabSnapshot.h)
# The importer's and the mapper's insides, not installed.
set(lablight_private_headers
  LabBuffer.h
  LabMapCache.h
  LabMappedFile.h
  LabMtl.h
  LabObjCount.h
  LabObjDiagnostics.h
  LabObjLineReader.h
  LabObjMesh.h
  LabObjParse.h
  LabObjPiece.h
  LabReadFile.h
  LabTriangulate.h)

vtk_module_add_module(LabLight::LabLight
  SOURCES ${lablight_sources}
  HEADERS ${lablight_classes_headers}
  NOWRAP_HEADERS ${lablight_nowrap_headers}
  PRIVATE_HEADERS ${lablight_private_headers})
vtk_module_include(LabLight::LabLight PRIVATE ${OSMESA_INCLUDE_DIR})
# tinyobjloader only reads MTL files inside the library: none of its headers is installed.
vtk_module_link(LabLight::LabLight
  PRIVATE OpenGL::EGL X11::X11 tinyobjloader::tinyobjloader ${CMAKE_DL_LIBS})
