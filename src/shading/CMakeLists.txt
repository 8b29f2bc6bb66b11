# The lab's GLSL, embedded as C strings so that a shader edit needs no C++ change. The path
# is this folder's: the ParaView plugin (paraview/) builds this module in a project of its own.
set(lablight_shader_sources)
foreach(shader LabLightingDec LabLightingImpl)
  vtk_encode_string(INPUT ${CMAKE_CURRENT_SOURCE_DIR}/../../shaders/${shader}.glsl
    HEADER_OUTPUT header SOURCE_OUTPUT source)
  list(APPEND lablight_shader_sources ${source})
endforeach()

vtk_module_add_module(LabLight::Shading
  SOURCES
    LabAttachedShading.cxx
    LabAttenuation.cxx
    LabColorSpace.cxx
    LabLightCulling.cxx
    LabLights.cxx
    LabShading.cxx
    LabShadingModel.cxx
    vtkLabInstancedMapper.cxx
    vtkLabLight.cxx
    vtkLabPolyDataMapper.cxx
    vtkLabShading.cxx
    private/LabCutouts.cxx
    private/LabLightRig.cxx
    private/LabReplacementChecks.cxx
    private/LabShaderCode.cxx
    private/LabShadowBaking.cxx
    private/LabShadowFrusta.cxx
    private/LabTileGrid.cxx
    private/vtkLabLightGrid.cxx
    private/vtkLabShadowMaps.cxx
    ${lablight_shader_sources}
  HEADERS vtkLabInstancedMapper.h vtkLabLight.h vtkLabPolyDataMapper.h vtkLabShading.h
  NOWRAP_HEADERS LabAttenuation.h LabColorSpace.h LabLightCulling.h LabLightParameters.h LabLights.h LabShading.h LabShadingModel.h)
# The light rig and the GLSL glue (private/) are not installed.
vtk_module_include(LabLight::Shading PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
