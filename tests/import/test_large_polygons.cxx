// A comb of 100,000 corners (25,000 teeth, concave everywhere) is triangulated exactly: the
// triangles add up to its shoelace area, none lies outside it, and drawn it covers the pixels
// whose centres lie inside it, tile by tile, on every backend. A fan from its first corner
// (what polygons above 4096 corners got before) covers the gaps between the teeth.
#include "LabObjTestFolder.h"
#include "LabImportSummary.h"
#include "LabTestSupport.h"
#include "LabTriangulate.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace
{
// Teeth of width 1 at x = 2k .. 2k + 1 from y = 1 to 3, on a base 0 <= y <= 1.
constexpr int teeth = 25000;
constexpr double width = 2 * teeth - 1;
constexpr double base = 1;
constexpr double top = 3;

/// The comb's corners, counter-clockwise: along the base, then back over the teeth.
std::vector<std::array<float, 3>> comb()
{
  std::vector<std::array<float, 3>> corners{ { 0, 0, 0 }, { float(width), 0, 0 } };
  for (int k = teeth - 1; k >= 0; --k)
  {
    corners.push_back({ float(2 * k + 1), float(top), 0 });
    corners.push_back({ float(2 * k), float(top), 0 });
    if (k > 0)
    {
      corners.push_back({ float(2 * k), float(base), 0 });
      corners.push_back({ float(2 * k - 1), float(base), 0 });
    }
  }
  return corners;
}

bool insideComb(double x, double y)
{
  if (x <= 0 || x >= width || y <= 0 || y >= top)
  {
    return false;
  }
  return y < base || int(std::floor(x)) % 2 == 0;
}

double shoelace(const std::vector<std::array<float, 3>>& corners)
{
  double twice = 0;
  for (size_t i = 0; i < corners.size(); ++i)
  {
    const auto& a = corners[i];
    const auto& b = corners[(i + 1) % corners.size()];
    twice += double(a[0]) * b[1] - double(b[0]) * a[1];
  }
  return twice / 2;
}

// The window of one tile: 16 pixels to a tooth, no pixel centre nearer an edge than half a pixel.
constexpr int tileWidth = 256;
constexpr int tileHeight = 64;
constexpr double pixel = 1.0 / 16;
}

using LargePolygons = labtest::ObjTestFolder;

TEST_F(LargePolygons, ACombIsTriangulatedToItsAreaWithNothingOutside)
{
  const std::vector<std::array<float, 3>> corners = comb();
  ASSERT_EQ(corners.size(), 100000u);
  const double area = shoelace(corners);
  EXPECT_DOUBLE_EQ(area, width * base + teeth * (top - base));
  std::vector<std::uint32_t> triangles;
  ASSERT_TRUE(lablight::obj::triangulatePolygon(corners, triangles));
  ASSERT_EQ(triangles.size(), 3 * (corners.size() - 2));
  double sum = 0;
  size_t outside = 0;
  for (size_t t = 0; t < triangles.size(); t += 3)
  {
    const auto& a = corners[triangles[t]];
    const auto& b = corners[triangles[t + 1]];
    const auto& c = corners[triangles[t + 2]];
    const double twice = (double(b[0]) - a[0]) * (double(c[1]) - a[1]) - (double(b[1]) - a[1]) * (double(c[0]) - a[0]);
    EXPECT_GT(twice, 0) << "triangle " << t / 3 << " turns the polygon's way";
    sum += twice / 2;
    // Its centre, and the middles of its edges moved a little towards it (the comb's own
    // edges lie on its boundary), lie inside the comb.
    const double cx = (double(a[0]) + b[0] + c[0]) / 3;
    const double cy = (double(a[1]) + b[1] + c[1]) / 3;
    outside += !insideComb(cx, cy);
    for (const auto& [p, q] : { std::pair{ a, b }, std::pair{ b, c }, std::pair{ c, a } })
    {
      const double mx = (double(p[0]) + q[0]) / 2;
      const double my = (double(p[1]) + q[1]) / 2;
      outside += !insideComb(mx + 1e-3 * (cx - mx), my + 1e-3 * (cy - my));
    }
  }
  EXPECT_NEAR(sum, area, 1e-9 * area);
  EXPECT_EQ(outside, 0u);
}

TEST_F(LargePolygons, ADrawnCombCoversThePixelsInsideIt)
{
  std::string obj;
  const std::vector<std::array<float, 3>> corners = comb();
  for (const auto& c : corners)
  {
    obj += "v " + std::to_string(c[0]) + " " + std::to_string(c[1]) + " 0\n";
  }
  obj += "f";
  for (size_t i = 1; i <= corners.size(); ++i)
  {
    obj += " " + std::to_string(i);
  }
  auto importer = this->importText(obj + "\n");
  ASSERT_EQ(importer->GetErrorMessage(), "");
  ASSERT_EQ(importer->GetImportedActors().size(), 1u);
  EXPECT_EQ(labtest::meshOf(importer, 0)->GetNumberOfPolys(), vtkIdType(corners.size() - 2));

  vtkSmartPointer<vtkRenderWindow> window = labtest::startWindow(tileWidth, tileHeight);
  ASSERT_TRUE(window);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);
  vtkActor* actor = importer->GetImportedActors()[0];
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(1, 1, 1);
  actor->SetTexture(nullptr);
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(tileHeight * pixel / 2);
  // Tiles along the whole comb: its ends and places between.
  for (const double left : { -4.0, 1000.0, 12345.0, 24996.0, 37770.0, width - 12 })
  {
    const double x = left + tileWidth * pixel / 2;
    const double y = 1.5;
    camera->SetFocalPoint(x, y, 0);
    camera->SetPosition(x, y, 10);
    camera->SetViewUp(0, 1, 0);
    camera->SetClippingRange(1, 20);
    const labtest::Image image = labtest::grab(window);
    long covered = 0;
    long expected = 0;
    for (int row = 0; row < tileHeight; ++row)
    {
      for (int column = 0; column < tileWidth; ++column)
      {
        covered += image.at(column, row)[0] > 127;
        const double px = left + (column + 0.5) * pixel;
        const double py = y + tileHeight * pixel / 2 - (row + 0.5) * pixel;
        expected += insideComb(px, py);
      }
    }
    EXPECT_GT(expected, tileWidth * tileHeight / 4) << "the tile at " << left << " shows the comb";
    EXPECT_EQ(covered, expected) << "the tile at " << left;
  }
}
