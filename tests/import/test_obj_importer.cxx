// vtkLabOBJImporter on small files written by each test: MTL values and maps, texture
// paths, normals, colours, parts and bad input.
#include "LabImportSummary.h"
#include "LabObjTestFolder.h"
#include "LabTestSupport.h"
#include "vtkLabShading.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkTexture.h>
#include <vtkTransform.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
const char* square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";

class ObjImporter : public labtest::ObjTestFolder
{
protected:
  /// A 2x2 PNG whose red channel is `red`.
  void image(const std::string& name, std::uint8_t red)
  {
    labtest::Image picture{ 2, 2, std::vector<std::uint8_t>(12, 0) };
    for (int i = 0; i < 4; ++i)
    {
      picture.rgb[3 * i] = red;
    }
    fs::create_directories((this->Folder / name).parent_path());
    labtest::writePng(picture, (this->Folder / name).string());
  }

  // A 2x2 PNG of `components` channels (1 grey, 4 RGBA), every one `value`.
  void uniformImage(const std::string& name, int components, std::uint8_t value)
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(2, 2, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, components);
    std::fill_n(static_cast<std::uint8_t*>(image->GetScalarPointer()), 4 * components, value);
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName((this->Folder / name).string().c_str());
    writer->Write();
  }
};

std::array<double, 3> colour(const double* c)
{
  return { c[0], c[1], c[2] };
}
}

TEST_F(ObjImporter, MtlValuesGoOntoTheProperty)
{
  this->write("m.mtl",
    "newmtl shiny\nKa 1 1 1\nKd 0.5 0.25 0.125\nKs 0.1 0.2 0.3\nNs 1.0e+02\nd 0.5\nKe 0.1 0 0\n"
    "Ni 1.5\nillum 2\nKm 7\nnewmtl plain\nKd 0.2 0.2 0.2\n");
  auto importer =
    this->importText(std::string("mtllib m.mtl\n") + square + "usemtl shiny\nf 1 2 3\nusemtl plain\nf 1 3 4\n");
  ASSERT_EQ(importer->GetErrorMessage(), "");
  ASSERT_EQ(importer->GetImportedActors().size(), 2u);
  vtkProperty* shiny = labtest::propertyOf(importer, 0);
  EXPECT_STREQ(shiny->GetMaterialName(), "shiny");
  EXPECT_EQ(colour(shiny->GetDiffuseColor()), (std::array<double, 3>{ 0.5, 0.25, 0.125 }));
  EXPECT_NEAR(shiny->GetSpecularColor()[2], 0.3, 1e-6);
  EXPECT_DOUBLE_EQ(shiny->GetSpecularPower(), 100); // with an exponent, and not divided by 4
  EXPECT_DOUBLE_EQ(shiny->GetOpacity(), 0.5);
  EXPECT_NEAR(shiny->GetEmissiveFactor()[0], 0.1, 1e-6);
  // No Ks is 0 (as tinyobjloader, assimp and OSPRay read it), no Ns the lab's 32.
  vtkProperty* plain = labtest::propertyOf(importer, 1);
  EXPECT_EQ(colour(plain->GetSpecularColor()), (std::array<double, 3>{ 0, 0, 0 }));
  EXPECT_DOUBLE_EQ(plain->GetSpecularPower(), 32);
  // The unknown key is only a detail.
  EXPECT_TRUE(importer->GetWarnings().empty()) << labtest::joined(importer->GetWarnings());
  ASSERT_EQ(importer->GetDetails().size(), 1u);
  EXPECT_EQ(importer->GetDetails()[0], "m.mtl: line 10: 'Km' skipped");
}

// tinyobjloader fills a missing Kd with 0.6 (or 0): a diffuse map would show at 60%, and a
// material with only Ns would be specular only. The contract's Kd is (1, 1, 1).
TEST_F(ObjImporter, NoKdIsWhite)
{
  this->write("m.mtl", "newmtl a\nmap_Kd nowhere.png\nnewmtl b\nNs 10\n");
  auto importer = this->importText(std::string("mtllib m.mtl\n") + square + "usemtl a\nf 1 2 3\nusemtl b\nf 1 3 4\n");
  ASSERT_EQ(importer->GetImportedActors().size(), 2u) << importer->GetErrorMessage();
  EXPECT_EQ(colour(labtest::propertyOf(importer, 0)->GetDiffuseColor()), (std::array<double, 3>{ 1, 1, 1 }));
  EXPECT_EQ(colour(labtest::propertyOf(importer, 1)->GetDiffuseColor()), (std::array<double, 3>{ 1, 1, 1 }));
  EXPECT_DOUBLE_EQ(labtest::propertyOf(importer, 1)->GetSpecularPower(), 10);
}

TEST_F(ObjImporter, NsZeroIsKeptAsWritten)
{
  this->write("m.mtl", "newmtl m\nNs 0\nKs 0.9 0.9 0.9\n");
  auto importer = this->importText(std::string("mtllib m.mtl\n") + square + "usemtl m\nf 1 2 3\n");
  EXPECT_DOUBLE_EQ(labtest::propertyOf(importer, 0)->GetSpecularPower(), 0); // the shader clamps it
}

// vtkProperty::SetSpecularPower stops at 128: Blender's usual Ns 250 to 1000 reaches the lab
// through vtkLabShading's shininess.
TEST_F(ObjImporter, NsAbove128ReachesTheLab)
{
  this->write("m.mtl", "newmtl m\nNs 400\n");
  auto importer = this->importText(std::string("mtllib m.mtl\n") + square + "usemtl m\nf 1 2 3\n");
  vtkProperty* property = labtest::propertyOf(importer, 0);
  EXPECT_DOUBLE_EQ(property->GetSpecularPower(), 128) << "plain VTK gets what it can draw";
  EXPECT_DOUBLE_EQ(vtkLabShading::GetShininess(property), 400);
}

// A diffuse map with translucent texels made the actor translucent (the map is also the
// actor's texture): VTK drew it in its translucent pass and the back of a closed model
// showed through, though the material's d is 1.
TEST_F(ObjImporter, AnOpaqueMaterialStaysOpaqueWithATranslucentMap)
{
  this->uniformImage("alpha.png", 4, 100);
  this->write("m.mtl", "newmtl opaque\nmap_Kd alpha.png\nnewmtl glass\nd 0.5\nmap_Kd alpha.png\n");
  auto importer =
    this->importText(std::string("mtllib m.mtl\n") + square + "usemtl opaque\nf 1 2 3\nusemtl glass\nf 1 3 4\n");
  ASSERT_EQ(importer->GetImportedActors().size(), 2u) << importer->GetErrorMessage();
  ASSERT_TRUE(importer->GetImportedActors()[0]->GetTexture()->IsTranslucent()) << "the map has alpha";
  EXPECT_FALSE(importer->GetImportedActors()[0]->HasTranslucentPolygonalGeometry());
  EXPECT_TRUE(importer->GetImportedActors()[1]->HasTranslucentPolygonalGeometry()) << "d 0.5 is translucent";
}

TEST_F(ObjImporter, NoMtlGivesTheDefaultMaterialAndOneWarning)
{
  auto importer = this->importText(std::string(square) + "usemtl red\nf 1 2 3\n");
  ASSERT_EQ(importer->GetImportedActors().size(), 1u);
  vtkProperty* property = labtest::propertyOf(importer, 0);
  EXPECT_EQ(colour(property->GetDiffuseColor()), (std::array<double, 3>{ 1, 1, 1 }));
  EXPECT_EQ(colour(property->GetSpecularColor()), (std::array<double, 3>{ 1, 1, 1 }));
  EXPECT_DOUBLE_EQ(property->GetSpecularPower(), 32);
  EXPECT_EQ(importer->GetWarnings(), std::vector<std::string>{ "model.obj: no mtllib: default material" });
}

TEST_F(ObjImporter, MissingMtlIsAWarning)
{
  auto importer = this->importText(std::string("mtllib gone.mtl\n") + square + "f 1 2 3\n");
  EXPECT_EQ(importer->GetErrorMessage(), "");
  EXPECT_EQ(importer->GetImportedActors().size(), 1u);
  EXPECT_EQ(importer->GetWarnings(),
    std::vector<std::string>{ "model.obj: line 1: MTL file 'gone.mtl' not found; default material" });
}

TEST_F(ObjImporter, EveryMtllibIsReadAndSetFileNameMTLOverrides)
{
  this->write("a.mtl", "newmtl a\nKd 1 0 0\n");
  this->write("b b.mtl", "newmtl b\nKd 0 1 0\n");
  this->write("other.mtl", "newmtl a\nKd 0 0 1\nnewmtl b\nKd 0 0 1\n");
  const std::string obj = this->write(
    "model.obj", std::string("mtllib a.mtl\n") + square + "mtllib b b.mtl\nusemtl a\nf 1 2 3\nusemtl b\nf 1 3 4\n");
  auto both = labtest::import(obj);
  ASSERT_EQ(both->GetImportedActors().size(), 2u);
  EXPECT_EQ(colour(labtest::propertyOf(both, 0)->GetDiffuseColor()), (std::array<double, 3>{ 1, 0, 0 }));
  EXPECT_EQ(colour(labtest::propertyOf(both, 1)->GetDiffuseColor()), (std::array<double, 3>{ 0, 1, 0 }));
  EXPECT_TRUE(both->GetWarnings().empty()) << labtest::joined(both->GetWarnings());

  vtkNew<vtkLabOBJImporter> overridden;
  overridden->SetFileName(obj.c_str());
  overridden->SetFileNameMTL((this->Folder / "other.mtl").c_str());
  overridden->Update();
  ASSERT_EQ(overridden->GetImportedActors().size(), 2u);
  EXPECT_EQ(colour(labtest::propertyOf(overridden, 0)->GetDiffuseColor()), (std::array<double, 3>{ 0, 0, 1 }));
  EXPECT_EQ(colour(labtest::propertyOf(overridden, 1)->GetDiffuseColor()), (std::array<double, 3>{ 0, 0, 1 }));
}

TEST_F(ObjImporter, MapsGoUnderTheLabsSamplerNames)
{
  for (const char* name : { "kd.png", "ks.png", "bump.png", "norm.png", "ke.png" })
  {
    this->image(name, 200);
  }
  // The last line is a map with no newline: it crashes vtkOBJImporter.
  this->write(
    "m.mtl", "newmtl m\nmap_Ks ks.png\nmap_Ke ke.png\nbump -bm 0.5 bump.png\nmap_Kd -s 2 3 1 -o 0.5 0.25 0 kd.png");
  this->write("n.mtl", "newmtl n\nnorm norm.png\nmap_Kd kd.png\n");
  auto importer = this->importText(std::string("mtllib m.mtl\nmtllib n.mtl\n") + square +
    "vn 0 0 1\nusemtl m\nf 1/1/1 2/2/1 3/3/1\nusemtl n\nf 1/1/1 3/3/1 4/4/1\n");
  ASSERT_EQ(importer->GetImportedActors().size(), 2u) << importer->GetErrorMessage();
  EXPECT_TRUE(importer->GetWarnings().empty()) << labtest::joined(importer->GetWarnings());
  vtkProperty* m = labtest::propertyOf(importer, 0);
  // "normalTex": the name VTK's mapper draws a normal map from (with the mesh's tangents).
  for (const char* sampler : { "diffuseTexture", "specularTexture", "normalTex", "emissiveTexture" })
  {
    EXPECT_NE(m->GetTexture(sampler), nullptr) << sampler;
  }
  EXPECT_DOUBLE_EQ(m->GetNormalScale(), 0.5) << "-bm";
  ASSERT_NE(labtest::meshOf(importer, 0)->GetPointData()->GetTangents(), nullptr) << "tangents for the normal map";
  vtkTexture* diffuse = m->GetTexture("diffuseTexture");
  EXPECT_EQ(importer->GetImportedActors()[0]->GetTexture(), diffuse) << "plain VTK shading multiplies the actor's";
  // -s and -o: u' = s u + o.
  ASSERT_NE(diffuse->GetTransform(), nullptr);
  double uv[3] = { 1, 1, 0 };
  diffuse->GetTransform()->TransformPoint(uv, uv);
  EXPECT_DOUBLE_EQ(uv[0], 2.5);
  EXPECT_DOUBLE_EQ(uv[1], 3.25);
  // kd.png is read once: the other material's texture (no transform) shares its image.
  vtkProperty* n = labtest::propertyOf(importer, 1);
  ASSERT_NE(n->GetTexture("normalTex"), nullptr);
  ASSERT_NE(n->GetTexture("diffuseTexture"), nullptr);
  EXPECT_NE(n->GetTexture("diffuseTexture"), diffuse);
  EXPECT_EQ(n->GetTexture("diffuseTexture")->GetInput(), diffuse->GetInput());
  EXPECT_EQ(n->GetTexture("diffuseTexture")->GetTransform(), nullptr);
  // Texture coordinates: a named array, also the active one.
  vtkPolyData* mesh = labtest::meshOf(importer, 0);
  ASSERT_NE(mesh->GetPointData()->GetTCoords(), nullptr);
  EXPECT_STREQ(mesh->GetPointData()->GetTCoords()->GetName(), "TextureCoordinates");
}

// A normal map needs texture coordinates and vertex normals: without, one warning, and the
// material goes on without it.
TEST_F(ObjImporter, NormalAndHeightMaps)
{
  this->image("norm.png", 200);
  this->uniformImage("height.png", 1, 128);
  this->write("m.mtl", "newmtl flat\nnorm norm.png\nnewmtl height\nbump height.png\n");
  auto noTexCoords = this->importText(std::string("mtllib m.mtl\n") + square + "usemtl flat\nf 1 2 3\n");
  ASSERT_EQ(noTexCoords->GetImportedActors().size(), 1u) << noTexCoords->GetErrorMessage();
  EXPECT_EQ(noTexCoords->GetWarnings(),
    std::vector<std::string>{ "model.obj: material 'flat': norm 'norm.png' needs texture coordinates and vertex "
                              "normals; the geometric normal is used" });
  EXPECT_EQ(labtest::propertyOf(noTexCoords, 0)->GetTexture("normalTex"), nullptr);
  // A one-channel bump map is a height map, drawn as the normal map it stands for.
  auto height =
    this->importText(std::string("mtllib m.mtl\n") + square + "vn 0 0 1\nusemtl height\nf 1/1/1 3/3/1 4/4/1\n");
  ASSERT_EQ(height->GetImportedActors().size(), 1u) << height->GetErrorMessage();
  EXPECT_TRUE(height->GetWarnings().empty()) << labtest::joined(height->GetWarnings());
  vtkTexture* normals = labtest::propertyOf(height, 0)->GetTexture("normalTex");
  ASSERT_NE(normals, nullptr);
  auto* image = vtkImageData::SafeDownCast(normals->GetInput());
  ASSERT_NE(image, nullptr);
  ASSERT_EQ(image->GetNumberOfScalarComponents(), 3);
  const auto* flat = static_cast<const std::uint8_t*>(image->GetScalarPointer());
  EXPECT_EQ((std::array<int, 3>{ flat[0], flat[1], flat[2] }), (std::array<int, 3>{ 128, 128, 255 }))
    << "a level height map: the normal straight up";
}

TEST_F(ObjImporter, OneImageSharedByMaterials)
{
  this->image("shared.png", 10);
  this->write("m.mtl", "newmtl a\nmap_Kd shared.png\nnewmtl b\nmap_Kd shared.png\nmap_Ks shared.png\n");
  auto importer =
    this->importText(std::string("mtllib m.mtl\n") + square + "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 1/1 3/3 4/4\n");
  EXPECT_EQ(labtest::summarize(importer).textures, 1u);
}

TEST_F(ObjImporter, WindowsPathsSpacesAndCase)
{
  this->image("maps/Wood Grain.PNG", 50);
  this->image("elsewhere/far.png", 60);
  this->write("m.mtl", "newmtl win\nmap_Kd .\\maps\\wood grain.png\nnewmtl far\nmap_Kd far.png\n");
  vtkNew<vtkLabOBJImporter> importer;
  importer->SetFileName(
    this
      ->write(
        "model.obj", std::string("mtllib m.mtl\n") + square + "usemtl win\nf 1/1 2/2 3/3\nusemtl far\nf 1/1 3/3 4/4\n")
      .c_str());
  importer->SetTexturePath((this->Folder / "elsewhere").c_str());
  importer->Update();
  ASSERT_EQ(importer->GetImportedActors().size(), 2u);
  EXPECT_TRUE(importer->GetWarnings().empty()) << labtest::joined(importer->GetWarnings());
  EXPECT_NE(labtest::propertyOf(importer, 0)->GetTexture("diffuseTexture"), nullptr);
  EXPECT_NE(labtest::propertyOf(importer, 1)->GetTexture("diffuseTexture"), nullptr);
}

TEST_F(ObjImporter, MissingMapIsOneWarningAndColoursStay)
{
  this->image("bad.png", 0);
  this->write("bad.png", "not a png");
  this->write("m.mtl", "newmtl m\nKd 0.5 0.5 0.5\nmap_Kd nowhere.png\nmap_Ks bad.png\n");
  auto importer = this->importText(std::string("mtllib m.mtl\n") + square + "usemtl m\nf 1/1 2/2 3/3\n");
  ASSERT_EQ(importer->GetImportedActors().size(), 1u);
  EXPECT_EQ(importer->GetWarnings(),
    (std::vector<std::string>{
      "model.obj: material 'm': map_Kd 'nowhere.png' not found; the material keeps its colours",
      "model.obj: material 'm': map_Ks 'bad.png' cannot be read as an image; the material keeps its colours" }));
  EXPECT_EQ(labtest::propertyOf(importer, 0)->GetDiffuseColor()[0], 0.5);
  EXPECT_EQ(labtest::propertyOf(importer, 0)->GetNumberOfTextures(), 0);
}

TEST_F(ObjImporter, OneActorPerMaterialWhateverTheUsemtlLines)
{
  std::string obj = "mtllib m.mtl\n" + std::string(square);
  for (int i = 0; i < 100; ++i)
  {
    obj += std::string("usemtl ") + (i % 2 ? "a" : "b") + "\nf 1 2 3\n";
  }
  this->write("m.mtl", "newmtl a\nnewmtl b\n");
  auto importer = this->importText(obj);
  const labtest::ImportSummary got = labtest::summarize(importer);
  EXPECT_EQ(got.actors, 2u);
  EXPECT_EQ(got.triangles, 100);
}

TEST_F(ObjImporter, NegativeIndicesAndFileNormals)
{
  auto importer = this->importText("v 0 0 0\nv 1 0 0\nv 1 1 0\nvn 0 0 -1\nf -3//-1 -2//-1 -1//-1\n");
  ASSERT_EQ(importer->GetImportedActors().size(), 1u);
  vtkPolyData* mesh = labtest::meshOf(importer, 0);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 3);
  double normal[3];
  mesh->GetPointData()->GetNormals()->GetTuple(0, normal);
  EXPECT_EQ(normal[2], -1);
  double p[3];
  mesh->GetPoint(mesh->GetPolys()->GetData()->GetComponent(1, 0), p);
  EXPECT_EQ(p[0], 0);
}

TEST_F(ObjImporter, ComputedNormalsFollowSmoothingGroups)
{
  // Two faces folded along the edge 2-3: smooth, they share its points and average
  // their normals; flat, each has its own.
  const std::string fold = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 0.5 1\n";
  auto smooth = this->importText(fold + "s 1\nf 1 2 3\nf 2 4 3\n");
  vtkPolyData* mesh = labtest::meshOf(smooth, 0);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 4);
  double shared[3];
  mesh->GetPointData()->GetNormals()->GetTuple(1, shared); // point 2 of the file
  EXPECT_NEAR(std::sqrt(shared[0] * shared[0] + shared[1] * shared[1] + shared[2] * shared[2]), 1, 1e-6);
  // Between the first face's (0, 0, 1) and the second's (-1, 0, 1) / sqrt(2).
  EXPECT_LT(shared[0], -0.1);
  EXPECT_GT(shared[2], 0.8);

  auto flat = this->importText(fold + "s off\nf 1 2 3\nf 2 4 3\n");
  mesh = labtest::meshOf(flat, 0);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 6);
  double first[3];
  mesh->GetPointData()->GetNormals()->GetTuple(0, first);
  EXPECT_NEAR(first[2], 1, 1e-6);
}

TEST_F(ObjImporter, VertexColoursBecomeScalars)
{
  auto importer = this->importText("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\nf 1 2 3\n");
  vtkDataArray* colours = labtest::meshOf(importer, 0)->GetPointData()->GetScalars();
  ASSERT_NE(colours, nullptr);
  EXPECT_STREQ(colours->GetName(), "VertexColors");
  EXPECT_EQ(colours->GetTuple3(1)[1], 255);
}

TEST_F(ObjImporter, ObjectAndGroupNamesAreKept)
{
  auto importer = this->importText(std::string(square) + "o house\ng wall\nf 1 2 3\ng roof tiles\nf 1 3 4\nl 1 2\n");
  const auto& parts = importer->GetParts();
  vtkDataArray* ids = labtest::meshOf(importer, 0)->GetCellData()->GetArray("PartId");
  ASSERT_NE(ids, nullptr);
  ASSERT_EQ(ids->GetNumberOfTuples(), 3);
  // Cells are ordered lines first, then triangles (VTK's order: verts, lines, polys).
  const auto part = [&](vtkIdType cell) { return parts.at(static_cast<size_t>(ids->GetTuple1(cell))); };
  EXPECT_EQ(part(0).group, "roof tiles");
  EXPECT_EQ(part(1).object, "house");
  EXPECT_EQ(part(1).group, "wall");
  EXPECT_EQ(part(2).group, "roof tiles");
}

TEST_F(ObjImporter, BadLinesNameTheFileAndLine)
{
  auto importer =
    this->importText("v 0 0 0\nv 1 nan 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\nf 1 3 9\nf 1 x 3\nvt 0.5\n");
  EXPECT_EQ(importer->GetErrorMessage(), "");
  EXPECT_EQ(labtest::summarize(importer).triangles, 1);
  EXPECT_EQ(importer->GetWarnings(),
    (std::vector<std::string>{ "model.obj: line 2: coordinate is not a finite number",
      "model.obj: line 5: '2' is an unusable vertex; element skipped",
      "model.obj: line 7: '9': vertex index 9 is out of range (4 so far); element skipped",
      "model.obj: line 8: expected v, v/vt, v//vn or v/vt/vn, got 'x'; element skipped",
      "model.obj: no mtllib: default material" }));
}

TEST_F(ObjImporter, NothingToImportIsOneErrorLine)
{
  EXPECT_EQ(this->importText("v 0 0 0\nf 1 2 3\n")->GetErrorMessage(),
    "model.obj: nothing could be imported: every element was skipped");
  EXPECT_EQ(this->importText("# only a comment\n")->GetErrorMessage(),
    "model.obj: no vertices, faces, lines or points to import");
  const char binary[] = "v 0 0 0\n\x01\x02\0binary";
  EXPECT_EQ(this->importText(std::string(binary, sizeof binary - 1))->GetErrorMessage(),
    "model.obj: line 2: binary data (a NUL byte); not an OBJ text file");
  auto missing = labtest::import((this->Folder / "none.obj").string());
  EXPECT_EQ(missing->GetErrorMessage(), "none.obj: does not exist");
  EXPECT_TRUE(missing->GetImportedActors().empty());
}

TEST_F(ObjImporter, PrintSelfShowsEverySetting)
{
  vtkNew<vtkLabOBJImporter> importer;
  importer->SetFileName(this->write("model.obj", std::string(square) + "g wall\nf 1 2 3\nf 1 2 99\n").c_str());
  importer->SetFileNameMTL("other.mtl");
  importer->SetTexturePath("maps");
  importer->Update();
  std::ostringstream printed;
  importer->Print(printed);
  for (const std::string& line : { "FileName: " + (this->Folder / "model.obj").string(),
         std::string("FileNameMTL: other.mtl"), std::string("TexturePath: maps"), std::string("ErrorMessage: (none)"),
         std::string("Warnings: 2"), std::string("Details: 0"), std::string("Parts: 2"), std::string("Actors: 1") })
  {
    EXPECT_NE(printed.str().find(line + "\n"), std::string::npos) << line << " not in\n" << printed.str();
  }
}
