# find_package(LabLight): the config and version files beside vtk_module_build's targets file.
include(CMakePackageConfigHelpers)
# The VTK modules that LabLight's public headers use: the DEPENDS of its vtk.module files.
set(LABLIGHT_VTK_PUBLIC_COMPONENTS "CommonCore CommonDataModel IOImport RenderingCore RenderingOpenGL2")
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/LabLightConfig.cmake.in
  ${PROJECT_BINARY_DIR}/LabLightConfig.cmake
  INSTALL_DESTINATION ${LABLIGHT_CMAKE_DESTINATION} PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/LabLightConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/LabLightConfig.cmake
  ${PROJECT_BINARY_DIR}/LabLightConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/LabLightTesting.cmake
  DESTINATION ${LABLIGHT_CMAKE_DESTINATION})
