vtk_module_add_module(LabLight::Import
  SOURCES
    LabImageFile.cxx
    LabImportedLights.cxx
    LabVtkMessages.cxx
    vtkLabGLTFImporter.cxx
    vtkLabOBJImporter.cxx
    vtkLabSceneImporter.cxx
    private/LabActorMaker.cxx
    private/LabGltfTangentSigns.cxx
    private/LabHeightMap.cxx
    private/LabTangents.cxx
    private/LabMapCache.cxx
    private/LabMappedFile.cxx
    private/LabMtl.cxx
    private/LabPbrMaterial.cxx
    private/LabObjCount.cxx
    private/LabObjDiagnostics.cxx
    private/LabObjMerger.cxx
    private/LabObjMesh.cxx
    private/LabObjParse.cxx
    private/LabObjPiece.cxx
    private/LabPolygonDelaunay.cxx
    private/LabOpenBeneath.cxx
    private/LabTriangulate.cxx
  HEADERS vtkLabGLTFImporter.h vtkLabOBJImporter.h vtkLabSceneImporter.h
  NOWRAP_HEADERS LabImageFile.h LabImportedLights.h LabObjPart.h LabVtkMessages.h)
# The parser's and the map loader's headers (private/) are not installed; LabImageFile.h
# is, for programs that read baselines and other images as safely as the maps.
vtk_module_include(LabLight::Import PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
# tinyobjloader (MTL files), libpng, libjpeg and stb_image (maps), CGAL (large polygons) are used inside the module only:
# none of their headers is installed.
vtk_module_link(LabLight::Import PRIVATE tinyobjloader::tinyobjloader PNG::PNG JPEG::JPEG PkgConfig::stb CGAL::CGAL)
