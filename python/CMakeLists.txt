# `import lablight`: the module's VTK classes wrapped with VTK's own Python wrapping, in a
# package beside Debian's vtkmodules (python3-vtk9).
find_package(VTK REQUIRED COMPONENTS Python WrappingPythonCore)
vtk_module_python_default_destination(LABLIGHT_PYTHON_DESTINATION)
set(LABLIGHT_PYTHON_DESTINATION ${LABLIGHT_PYTHON_DESTINATION} PARENT_SCOPE)

# The CMake files for wrapping modules that build on ours are not installed.
vtk_module_wrap_python(MODULES ${lablight_modules} TARGET LabLight::Python
  PYTHON_PACKAGE lablight MODULE_DESTINATION ${LABLIGHT_PYTHON_DESTINATION}
  SOABI ${Python3_SOABI} INSTALL_HEADERS OFF)

# The extension lives in <prefix>/<site dir>/lablight and finds liblablight-* in the library folder.
file(RELATIVE_PATH lablight_python_to_lib
  /${LABLIGHT_PYTHON_DESTINATION}/lablight /${CMAKE_INSTALL_LIBDIR})
foreach(part Import Shading Context)
  set_target_properties(LabLight${part}Python PROPERTIES INSTALL_RPATH "$ORIGIN/${lablight_python_to_lib}")
endforeach()

# lablight.testing (image regression tests from Python) runs the lablight program beside it.
foreach(file __init__.py testing.py)
  configure_file(lablight/${file} ${PROJECT_BINARY_DIR}/${LABLIGHT_PYTHON_DESTINATION}/lablight/${file} COPYONLY)
  install(FILES lablight/${file} DESTINATION ${LABLIGHT_PYTHON_DESTINATION}/lablight)
endforeach()
