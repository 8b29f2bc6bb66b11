// vtkLabOBJImporter on hostile lines, each written by its test: smoothing groups of any
// size, polygons of 100,000 vertices, numbers too small or too large for a float, and
// indices beyond anything the file can hold.
#include "LabObjTestFolder.h"
#include "LabTestSupport.h"

#include <vtkActor.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace
{
using ObjHostile = labtest::ObjTestFolder;

const std::string triangle = "v 0 0 0\nv 1 0 0\nv 1 1 0\n";
const std::string noMtllib = "model.obj: no mtllib: default material";

/// `n` points on the unit circle, then one face through all of them.
std::string disc(size_t n)
{
  std::string text;
  for (size_t i = 0; i < n; ++i)
  {
    const double angle = 2 * M_PI * double(i) / double(n);
    text += "v " + std::to_string(std::cos(angle)) + " " + std::to_string(std::sin(angle)) + " 0\n";
  }
  text += "f";
  for (size_t i = 1; i <= n; ++i)
  {
    text += " " + std::to_string(i);
  }
  return text + "\n";
}

/// The sum of the triangles' areas, and the length of the sum of their signed areas:
/// equal when none overlaps another.
std::pair<double, double> areas(vtkPolyData* mesh)
{
  double sum = 0;
  double normal[3] = { 0, 0, 0 };
  vtkDataArray* ids = mesh->GetPolys()->GetConnectivityArray();
  for (vtkIdType t = 0; t < ids->GetNumberOfTuples(); t += 3)
  {
    double a[3], b[3], c[3];
    mesh->GetPoint(static_cast<vtkIdType>(ids->GetTuple1(t)), a);
    mesh->GetPoint(static_cast<vtkIdType>(ids->GetTuple1(t + 1)), b);
    mesh->GetPoint(static_cast<vtkIdType>(ids->GetTuple1(t + 2)), c);
    const double z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    sum += std::fabs(z) / 2;
    normal[2] += z / 2;
  }
  return { sum, std::fabs(normal[2]) };
}
}

// `s -99999999` made a smoothing group whose normal key read as a file normal's index:
// the normals were read far outside their array (a segfault, nothing printed).
TEST_F(ObjHostile, SmoothingGroupsOutOfRangeAreFlatWithAWarning)
{
  for (const char* group : { "-99999999", "-1", "4294967296", "1.5" })
  {
    SCOPED_TRACE(group);
    auto importer = this->importText(triangle + "s " + group + "\nf 1 2 3\n");
    ASSERT_EQ(importer->GetErrorMessage(), "");
    EXPECT_EQ(importer->GetWarnings(),
      (std::vector<std::string>{
        "model.obj: line 4: expected a smoothing group number (0 to 4294967295) or 'off', got '" + std::string(group) +
          "'; flat",
        noMtllib }));
    vtkDataArray* normals = labtest::meshOf(importer, 0)->GetPointData()->GetNormals();
    ASSERT_NE(normals, nullptr);
    EXPECT_EQ(normals->GetTuple3(0)[2], 1); // the face's own normal
  }
}

TEST_F(ObjHostile, TheLargestSmoothingGroupIsAGroup)
{
  // Two faces folded along 2-3 share their points and normals in one group.
  auto importer = this->importText(triangle + "v 2 0.5 1\ns 4294967295\nf 1 2 3\nf 2 4 3\n");
  EXPECT_EQ(importer->GetWarnings(), std::vector<std::string>{ noMtllib });
  vtkPolyData* mesh = labtest::meshOf(importer, 0);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 4);
  double shared[3];
  mesh->GetPointData()->GetNormals()->GetTuple(1, shared);
  EXPECT_LT(shared[0], -0.1); // between (0, 0, 1) and (-1, 0, 1) / sqrt(2)
  EXPECT_GT(shared[2], 0.8);
}

// Ear clipping is quadratic: a 100,000-vertex polygon took 17-32 s, a 17M-index line ran
// past a minute. Above earClippingLimit (4096) vertices a polygon is triangulated in n log n.
TEST_F(ObjHostile, AHugePolygonIsTriangulatedInBoundedTime)
{
  const auto start = std::chrono::steady_clock::now();
  auto importer = this->importText(disc(100000));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(importer->GetErrorMessage(), "");
  EXPECT_EQ(importer->GetWarnings(), std::vector<std::string>{ noMtllib });
  vtkPolyData* mesh = labtest::meshOf(importer, 0);
  EXPECT_EQ(mesh->GetNumberOfPolys(), 99998);
  const auto [sum, signedSum] = areas(mesh);
  EXPECT_NEAR(sum, M_PI, 1e-3);
  EXPECT_NEAR(signedSum, sum, 1e-6);
  EXPECT_LT(seconds, 10) << "bounded: the ear clipping it replaces took 17-32 s here";
}

// A huge polygon whose edges cross (the disc's corners in a scrambled order) cannot be
// triangulated as a simple one: it is fanned, n - 2 triangles, with one warning.
TEST_F(ObjHostile, AHugePolygonThatCrossesItselfIsFannedWithAWarning)
{
  const size_t n = 5000;
  std::string text = disc(n);
  text.erase(text.rfind("f"));
  text += "f";
  for (size_t i = 0; i < n; ++i)
  {
    text += " " + std::to_string(1 + (i * 1237) % n); // 1237 and 5000 share no factor: each corner once
  }
  auto importer = this->importText(text + "\n");
  ASSERT_EQ(importer->GetErrorMessage(), "");
  EXPECT_EQ(importer->GetWarnings(),
    (std::vector<std::string>{ noMtllib,
      "model.obj: 1 polygon(s) of more than 4096 corners not simple (edges that cross, a corner repeated): "
      "triangulated as fans from their first corner" }));
  EXPECT_EQ(labtest::meshOf(importer, 0)->GetNumberOfPolys(), vtkIdType(n - 2));
}

TEST_F(ObjHostile, APolygonAtTheLimitIsStillEarClipped)
{
  // A concave star of 4096 points, its tips at radius 1 and its notches at 0.5: a fan
  // would overlap itself, ear clipping covers it exactly once.
  std::string text;
  const size_t n = 4096;
  for (size_t i = 0; i < n; ++i)
  {
    const double angle = 2 * M_PI * double(i) / double(n);
    const double radius = i % 2 ? 0.5 : 1;
    text += "v " + std::to_string(radius * std::cos(angle)) + " " + std::to_string(radius * std::sin(angle)) + " 0\n";
  }
  text += "f";
  for (size_t i = n; i >= 1; --i) // clockwise: the projection turns it round
  {
    text += " " + std::to_string(i);
  }
  auto importer = this->importText(text + "\n");
  EXPECT_EQ(importer->GetWarnings(), std::vector<std::string>{ noMtllib });
  vtkPolyData* mesh = labtest::meshOf(importer, 0);
  EXPECT_EQ(mesh->GetNumberOfPolys(), 4094);
  const auto [sum, signedSum] = areas(mesh);
  EXPECT_NEAR(signedSum, sum, 1e-9 * sum);
  EXPECT_GT(sum, 1.5); // between the notches' disc (0.79) and the tips' (3.14)
}

// SketchUp writes `vt 0.5 -2.07453e-048`: from_chars refused it as out of range.
TEST_F(ObjHostile, NumbersTooSmallForAFloatAreReadAsStrtofReadsThem)
{
  auto importer = this->importText("v 0 0 0\nv 1 1e-40 0\nv 1 1 -2.07453e-048\nvt 0.5 -2.07453e-048\n"
                                   "vt 1e-46 1\nvt 0.25 0.75\nf 1/1 2/2 3/3\n");
  ASSERT_EQ(importer->GetErrorMessage(), "");
  EXPECT_EQ(importer->GetWarnings(), std::vector<std::string>{ noMtllib });
  vtkPolyData* mesh = labtest::meshOf(importer, 0);
  double p[3];
  mesh->GetPoint(1, p);
  EXPECT_EQ(static_cast<float>(p[1]), 1e-40f); // the nearest denormal
  mesh->GetPoint(2, p);
  EXPECT_EQ(p[2], 0);
  vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
  EXPECT_EQ(uv->GetTuple2(0)[0], 0.5);
  EXPECT_EQ(uv->GetTuple2(0)[1], 0);
  EXPECT_EQ(uv->GetTuple2(1)[0], 0);
}

TEST_F(ObjHostile, NumbersTooLargeForAFloatStayRefused)
{
  auto importer = this->importText("v 0 0 0\nv 1e39 0 0\nv 1 1 0\nv 0 1 0\nvt 1 -1e39\nf 1 3 4\n");
  ASSERT_EQ(importer->GetErrorMessage(), "");
  EXPECT_EQ(importer->GetWarnings(),
    (std::vector<std::string>{ "model.obj: line 2: expected a number, got '1e39'",
      "model.obj: line 5: vt: expected a number, got '-1e39'", noMtllib }));
  EXPECT_EQ(labtest::meshOf(importer, 0)->GetNumberOfPolys(), 1);
}

TEST_F(ObjHostile, IndicesBeyondTheFileAreRefusedWithAWarning)
{
  auto importer = this->importText(triangle +
    "vt 0 0\nf 1 2 99999999999999999999\nf -4 1 2\nf 1/-99999999999999999999 2/1 3/1\n"
    "f 1 2 -9223372036854775808\nf 1 2 0\nf 1 2 3/18446744073709551617\nf 1 2 3\n");
  ASSERT_EQ(importer->GetErrorMessage(), "");
  EXPECT_EQ(importer->GetWarnings(),
    (std::vector<std::string>{
      "model.obj: line 5: '99999999999999999999': vertex index of more than 18 digits is out of range (3 so far); "
      "element skipped",
      "model.obj: line 6: '-4': vertex index -4 is out of range (3 so far); element skipped",
      "model.obj: line 7: '1/-99999999999999999999': texture coordinate index of more than 18 digits is out of range "
      "(1 so far); element skipped",
      "model.obj: line 8: '-9223372036854775808': vertex index of more than 18 digits is out of range (3 so far); "
      "element skipped",
      "model.obj: line 9: '0': vertex index 0 is out of range (3 so far); element skipped",
      "model.obj: line 10: '3/18446744073709551617': texture coordinate index of more than 18 digits is out of "
      "range (1 so far); element skipped",
      noMtllib }));
  EXPECT_EQ(labtest::meshOf(importer, 0)->GetNumberOfPolys(), 1);
}

// Found by fuzzing: with no corner in the whole file, the face took the address of the
// first element of an empty array (UBSan: reference binding to null pointer).
TEST_F(ObjHostile, FacesWithNoCornersAreSkippedWithAWarning)
{
  auto importer = this->importText("v 0 0 0\nf\nl\n");
  EXPECT_EQ(importer->GetErrorMessage(), "model.obj: nothing could be imported: every element was skipped");
  EXPECT_EQ(importer->GetWarnings(),
    (std::vector<std::string>{ "model.obj: line 2: needs at least 3 vertices, got 0; element skipped",
      "model.obj: line 3: needs at least 2 vertices, got 0; element skipped", noMtllib }));
}
