# The application's layers, apart from main(), so that tests can reach them:
# cli/ (the command line), scene/ (scene files and building them in VTK), output/ (PNG
# files and baselines), viewer/ (the window and its keys), batch/ (--batch: manifests, the
# processes cases run in, the reports).
add_library(LabLightApp STATIC
  LabHugePageMalloc.cxx
  LabValueRanges.cxx
  batch/LabBatch.cxx
  batch/LabBatchRun.cxx
  batch/LabBatchWorker.cxx
  batch/LabChildProcess.cxx
  batch/LabHtmlReport.cxx
  batch/LabJsonReport.cxx
  batch/LabJunitReport.cxx
  batch/LabManifest.cxx
  batch/LabWindowCache.cxx
  batch/LabWorkerProcess.cxx
  cli/LabLightOption.cxx
  cli/LabNumbers.cxx
  cli/LabOptions.cxx
  output/LabDifferenceImage.cxx
  output/LabMetrics.cxx
  output/LabPixelsMetric.cxx
  output/LabReference.cxx
  output/LabRender.cxx
  output/LabSsimMetric.cxx
  output/LabVtkMetric.cxx
  scene/LabColormaps.cxx
  scene/LabDataActors.cxx
  scene/LabDataFiles.cxx
  scene/LabDataLook.cxx
  scene/LabFileChecks.cxx
  scene/LabPlyColours.cxx
  scene/LabPlyHeader.cxx
  scene/LabJsonFile.cxx
  scene/LabModels.cxx
  scene/LabScene.cxx
  scene/LabSceneBuilder.cxx
  viewer/LabDecimatedCopies.cxx
  viewer/LabFrameBudget.cxx
  viewer/LabImageReduction.cxx
  viewer/LabInteractiveFrames.cxx
  viewer/LabViewer.cxx
  viewer/LabViewerWindow.cxx
  viewer/vtkLabInteractorStyle.cxx
  vtkLabOutputWindow.cxx)
target_include_directories(LabLightApp PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_CURRENT_SOURCE_DIR}/scene
  ${CMAKE_CURRENT_SOURCE_DIR}/output ${CMAKE_CURRENT_SOURCE_DIR}/viewer ${CMAKE_CURRENT_SOURCE_DIR}/batch)
# Baselines are read with the import module's safe PNG decoder (LabImageFile.h); renders are
# written with libpng (LabRender.cxx).
target_link_libraries(LabLightApp
  PUBLIC LabLight::Import LabLight::Shading LabLight::Context ${VTK_LIBRARIES}
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json PNG::PNG)
target_compile_definitions(LabLightApp PRIVATE LABLIGHT_VERSION="${PROJECT_VERSION}")

add_executable(lablight main.cxx)
target_link_libraries(lablight PRIVATE LabLightApp)
target_compile_definitions(lablight PRIVATE LABLIGHT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
vtk_module_autoinit(TARGETS lablight MODULES ${VTK_LIBRARIES})
install(TARGETS lablight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The man page is made from --help by help2man, with doc/lablight.h2m's sections (scene files,
# exit status, examples), so that its options are always the program's.
find_program(HELP2MAN help2man REQUIRED)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lablight.1
  COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${HELP2MAN} -DPROGRAM=$<TARGET_FILE:lablight>
    -DINCLUDE=${CMAKE_CURRENT_SOURCE_DIR}/doc/lablight.h2m -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/lablight.1
    -P ${CMAKE_CURRENT_SOURCE_DIR}/doc/lablight-man.cmake
  DEPENDS lablight doc/lablight.h2m doc/lablight-man.cmake VERBATIM)
add_custom_target(lablight_man ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/lablight.1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lablight.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES doc/lablight.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
  RENAME lablight)
