# The LabLight plugin for ParaView 5.11 (Debian's, with its own VTK 9.2): the lab shading as
# the representation "Lab Surface" and the lab's terms on ParaView's lights. The shading
# module (src/shading) is compiled again here, against ParaView's VTK: ParaView's VTK symbols
# carry no ABI namespace and clash with the system VTK 9.1 that the main build links.
# Built by scripts/paraview-build, inside the bookworm-paraview chroot (README, ParaView).
cmake_minimum_required(VERSION 3.16)
project(LabLightParaView VERSION 0.1.0 LANGUAGES C CXX)

include(${PROJECT_SOURCE_DIR}/../cmake/LabLightCompiler.cmake)

# ParaView's config refers to Python3's targets without looking for them itself.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)

include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)

paraview_plugin_scan(
  PLUGIN_FILES ${PROJECT_SOURCE_DIR}/LabLight/paraview.plugin
  PROVIDES_PLUGINS lablight_plugins
  ENABLE_BY_DEFAULT ON)
# Each plugin lands in lib/paraview-5.11/plugins/NAME/NAME.so, where PV_PLUGIN_PATH finds it.
paraview_plugin_build(
  PLUGINS ${lablight_plugins}
  RUNTIME_DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY_DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY_SUBDIRECTORY paraview-5.11/plugins
  TARGET lablight_paraview_plugins)

# Bookworm's expat breaks ParaView 5.11's XML readers: the library that mends them (expat/).
add_subdirectory(expat)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
