# What the tests share: running programs, backends and snapshots, the CPU reference of the
# lighting contract, a checker texture, and summaries of imports.
add_library(LabTestSupport STATIC LabTestSupport.cxx LabProcess.cxx)
target_include_directories(LabTestSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Its check that no shader replacement missed reads the shading's private counts.
target_include_directories(LabTestSupport PRIVATE ${PROJECT_SOURCE_DIR}/src/shading/private)
# PNGs are read with the import module's safe decoder (LabImageFile.h), as lablight reads them.
target_link_libraries(LabTestSupport PUBLIC
  LabLight::Import LabLight::Shading LabLight::Context ${VTK_LIBRARIES} GTest::gtest GTest::gtest_main)
target_compile_definitions(LabTestSupport PUBLIC
  LABLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LABLIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")

add_library(LabLightingReference STATIC LabLightingReference.cxx LabCheckerTexture.cxx)
target_include_directories(LabLightingReference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(LabLightingReference PUBLIC LabTestSupport glm::glm)

add_library(LabImportSummary STATIC LabImportSummary.cxx)
target_link_libraries(LabImportSummary PUBLIC LabTestSupport)

# Corrupt, truncated and lying image files for the decoders' tests (zlib comes with libpng).
add_library(LabHostileImages STATIC LabHostileImages.cxx)
target_include_directories(LabHostileImages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(LabHostileImages PUBLIC ${VTK_LIBRARIES} PRIVATE ZLIB::ZLIB)
