vtk_module_add_module(LabLight::Context
  SOURCES
    LabAntiAliasing.cxx
    LabBackend.cxx
    LabOSMesa.cxx
    LabSnapshot.cxx
    vtkLabEGLRenderWindow.cxx
    vtkLabHeadlessRenderWindow.cxx
    vtkLabOSMesaRenderWindow.cxx
    private/LabGlewLookup.cxx
  HEADERS vtkLabEGLRenderWindow.h vtkLabHeadlessRenderWindow.h vtkLabOSMesaRenderWindow.h
  NOWRAP_HEADERS LabAntiAliasing.h LabBackend.h LabOSMesa.h LabSnapshot.h)
# GLEW's entry-point lookup under OSMesa (private/) is not installed.
vtk_module_include(LabLight::Context PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private ${OSMESA_INCLUDE_DIR})
vtk_module_link(LabLight::Context PRIVATE OpenGL::EGL X11::X11 ${CMAKE_DL_LIBS})
