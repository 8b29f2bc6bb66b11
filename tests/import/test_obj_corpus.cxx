// Every OBJ file of Debian's assimp-testmodels imports with the counts written here
// (each checked by hand once against the file), or fails with the message written here.
#include "LabImportSummary.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

namespace fs = std::filesystem;
using labtest::ImportSummary;

namespace
{
struct Expected
{
  size_t actors;
  long triangles;
  long lines;
  long vertices;
  size_t textures;
  std::string error;   // the whole error line, or empty: imports
  std::string warning; // part of one warning, or empty: none expected
};

// Triangles: a quad gives 2, an n-gon n - 2 (box_longline's one face has 936 corners,
// concave_polygon's 66). `p a b c d` gives 4 vertex cells, `l ...` one polyline.
const std::map<std::string, Expected> corpus = {
  { "OBJ/WusonOBJ.obj", { 1, 3732, 0, 0, 0, "", "no mtllib" } },
  { "OBJ/box.obj", { 1, 12, 0, 0, 0, "", "no mtllib" } },
  { "OBJ/box_UTF16BE.obj", { 0, 0, 0, 0, 0, "box_UTF16BE.obj: line 1: UTF-16 text; OBJ must be ASCII or UTF-8", "" } },
  { "OBJ/box_longline.obj", { 1, 944, 0, 0, 0, "", "no mtllib" } },
  { "OBJ/box_mat_with_spaces.obj", { 1, 12, 0, 0, 0, "", "" } },
  { "OBJ/box_without_lineending.obj", { 1, 12, 0, 0, 0, "", "no mtllib" } },
  { "OBJ/concave_polygon.obj", { 1, 64, 0, 0, 0, "", "" } },
  // Its mtllib names cube_mtllib_after_g.mat, which is not there.
  { "OBJ/cube_mtllib_after_g.obj", { 1, 12, 0, 0, 0, "", "line 2: MTL file 'cube_mtllib_after_g.mat' not found" } },
  { "OBJ/cube_usemtl.obj", { 3, 12, 0, 0, 0, "", "line 21: material 'mtl3' is not in the MTL" } },
  { "OBJ/cube_with_vertexcolors.obj", { 1, 12, 0, 0, 0, "", "no mtllib" } },
  { "OBJ/cube_with_vertexcolors_uni.obj", { 1, 12, 0, 0, 0, "", "no mtllib" } },
  { "OBJ/empty_mat.obj", { 1, 256, 0, 0, 0, "", "" } },
  { "OBJ/multiple_spaces.obj", { 1, 1, 0, 0, 0, "", "no mtllib" } },
  // `3.1+e2` is not a number: those vertices are skipped, the face uses others.
  { "OBJ/number_formats.obj", { 1, 1, 0, 0, 0, "", "line 11: expected a number, got '3.1+e2'" } },
  // Vertices and no elements: a point cloud.
  { "OBJ/point_cloud.obj", { 1, 0, 0, 3, 0, "", "no mtllib" } },
  { "OBJ/regr01.obj", { 12, 2710, 0, 0, 0, "", "" } },
  { "OBJ/regr_3429812.obj", { 1, 4, 0, 0, 0, "", "" } },
  // Colours on two of its five vertices ("v x y z r g b"): the triangles take none.
  { "OBJ/only_a_part_of_vertexcolors.obj", { 1, 3, 0, 0, 0, "", "no mtllib" } },
  { "OBJ/space_in_material_name.obj", { 1, 64, 0, 0, 0, "", "" } },
  // Five materials, four used, each with its own map_Kd written `.\file.jpg`.
  { "OBJ/spider.obj", { 4, 1368, 0, 0, 4, "", "" } },
  { "OBJ/testline.obj", { 1, 0, 6, 0, 0, "", "no mtllib" } },
  { "OBJ/testmixed.obj", { 1, 12, 6, 24, 0, "", "no mtllib" } },
  { "OBJ/testpoints.obj", { 1, 0, 0, 24, 0, "", "no mtllib" } },
  { "invalid/empty.obj", { 0, 0, 0, 0, 0, "empty.obj: the file is empty", "" } },
  // Faces with index 12 (of 8) and index 0 are skipped; -1 is the last vertex.
  { "invalid/malformed.obj", { 1, 8, 0, 0, 0, "", "line 23: '12': vertex index 12 is out of range (8 so far)" } },
  { "invalid/malformed2.obj", { 1, 10, 0, 0, 0, "", "line 23: needs at least 3 vertices, got 0" } },
};

const fs::path assimp = "/usr/share/assimp/models";

// Files of assimp-testmodels 5.4 (trixie) that bookworm's 5.2 has not: listed, and absent there.
const std::set<std::string> since54 = { "OBJ/only_a_part_of_vertexcolors.obj" };

bool installed(const std::string& relative)
{
  return since54.count(relative) == 0 || fs::exists(assimp / relative);
}

bool hasWarning(vtkLabOBJImporter* importer, const std::string& part)
{
  for (const std::string& line : importer->GetWarnings())
  {
    if (line.find(part) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}
}

TEST(ObjCorpus, EveryFileIsListed)
{
  ASSERT_TRUE(fs::is_directory(assimp / "OBJ")) << "install assimp-testmodels (packages.txt)";
  size_t found = 0;
  for (const char* folder : { "OBJ", "invalid", "../models-nonbsd/OBJ" })
  {
    std::error_code error;
    for (fs::recursive_directory_iterator it(assimp / folder, error), end; !error && it != end; ++it)
    {
      std::string extension = it->path().extension().string();
      std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
      if (extension == ".obj")
      {
        ++found;
        const std::string relative = fs::relative(it->path(), assimp).string();
        EXPECT_EQ(corpus.count(relative), 1u) << relative << " is new: check it by hand and list it";
      }
    }
  }
  size_t absent = 0;
  for (const std::string& relative : since54)
  {
    absent += installed(relative) ? 0 : 1;
  }
  EXPECT_EQ(found, corpus.size() - absent);
}

TEST(ObjCorpus, ImportsAsListed)
{
  for (const auto& [relative, expected] : corpus)
  {
    if (!installed(relative))
    {
      continue;
    }
    SCOPED_TRACE(relative);
    auto importer = labtest::import((assimp / relative).string());
    const ImportSummary got = labtest::summarize(importer);
    EXPECT_EQ(importer->GetErrorMessage(), expected.error);
    EXPECT_EQ(got.actors, expected.actors);
    EXPECT_EQ(got.triangles, expected.triangles);
    EXPECT_EQ(got.lines, expected.lines);
    EXPECT_EQ(got.vertices, expected.vertices);
    EXPECT_EQ(got.textures, expected.textures);
    if (expected.warning.empty())
    {
      EXPECT_TRUE(importer->GetWarnings().empty()) << labtest::joined(importer->GetWarnings());
    }
    else
    {
      EXPECT_TRUE(hasWarning(importer, expected.warning)) << labtest::joined(importer->GetWarnings());
    }
  }
}

TEST(ObjCorpus, ConcavePolygonIsCoveredExactlyOnce)
{
  // A correct triangulation of a simple polygon adds up to its area; a fan over a
  // concave polygon overlaps itself and adds up to more.
  auto importer = labtest::import((assimp / "OBJ/concave_polygon.obj").string());
  ASSERT_EQ(importer->GetImportedActors().size(), 1u);
  vtkPolyData* mesh = labtest::meshOf(importer, 0);
  double triangles = 0;
  double normal[3] = { 0, 0, 0 };
  const vtkIdType* ids = nullptr;
  vtkIdType n = 0;
  mesh->GetPolys()->InitTraversal();
  while (mesh->GetPolys()->GetNextCell(n, ids))
  {
    ASSERT_EQ(n, 3);
    double a[3], b[3], c[3];
    mesh->GetPoint(ids[0], a);
    mesh->GetPoint(ids[1], b);
    mesh->GetPoint(ids[2], c);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double cross[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    triangles += 0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    for (int k = 0; k < 3; ++k)
    {
      normal[k] += 0.5 * cross[k];
    }
  }
  // All triangles face one way and none overlaps: |sum of signed areas| = sum of areas.
  const double signedArea = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  EXPECT_GT(triangles, 0.2); // a ring, 1.2 wide and 0.04 thick, cut by a bridge
  EXPECT_NEAR(triangles, signedArea, 1e-6 * triangles);
}
