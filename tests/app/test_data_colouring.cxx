// The analytic check of colouring by an array: a quad whose point array s is its x, coloured
// through a colormap under a known light, matches the lab's CPU reference with the colormap's
// published colour as Kd, at sampled pixels; on every backend.
#include "LabDataActors.h"
#include "LabFeatureScene.h"
#include "LabLights.h"

#include <vtkActor.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace
{
// One 8-bit step either way for rasterising and rounding, as test_vtk_features allows.
constexpr double tolerance = 2.0;

const lablight::LightParameters frontLight = lablight::directionalLight({ 0, 0, -1 }, { 0.8, 0.8, 0.8 }, 0.2, 0.5);

struct Knot
{
  double at;
  glm::dvec3 rgb;
};

// Published values, independent of the app's table: matplotlib's viridis at entries 0, 32, ... 255.
const std::vector<Knot> viridis{ { 0.0, { 0.267004, 0.004874, 0.329415 } }, { 0.125, { 0.282623, 0.140926, 0.457517 } },
  { 0.25, { 0.229739, 0.322361, 0.545706 } }, { 0.375, { 0.172719, 0.448791, 0.557885 } },
  { 0.5, { 0.127568, 0.566949, 0.550556 } }, { 0.625, { 0.157851, 0.683765, 0.501686 } },
  { 0.75, { 0.369214, 0.788888, 0.382914 } }, { 0.875, { 0.678489, 0.863742, 0.189503 } },
  { 1.0, { 0.993248, 0.906157, 0.143936 } } };
const std::vector<Knot> grayscale{ { 0.0, glm::dvec3(0.0) }, { 1.0, glm::dvec3(1.0) } };

glm::dvec3 mapped(const std::vector<Knot>& knots, double t)
{
  t = glm::clamp(t, 0.0, 1.0);
  for (size_t i = 1; i < knots.size(); ++i)
  {
    if (t <= knots[i].at)
    {
      const double f = (t - knots[i - 1].at) / (knots[i].at - knots[i - 1].at);
      return glm::mix(knots[i - 1].rgb, knots[i].rgb, f);
    }
  }
  return knots.back().rgb;
}

// The quad -1..1 of 64x64 cells (its vertices fall on viridis' knots), s = x.
vtkSmartPointer<vtkPolyData> linearQuad()
{
  vtkSmartPointer<vtkPolyData> quad = labtest::featureQuad(true, 64);
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
  {
    s->InsertNextValue(quad->GetPoint(i)[0]);
  }
  quad->GetPointData()->AddArray(s);
  return quad;
}

void expectColormapAsKd(lablight::Colormap colormap, const std::vector<Knot>& knots, double low, double high)
{
  lablight::DataLook look;
  look.scalars = lablight::parseScalars("s");
  look.colormap = colormap;
  look.range = std::array<double, 2>{ low, high };
  const labtest::FeatureScene scene = labtest::featureScene(labtest::Shading::Lab,
    [&look](vtkRenderer* renderer)
    {
      renderer->AddLight(lablight::makeLight(frontLight));
      for (vtkActor* actor : lablight::dataActors("quad", { linearQuad() }, look).actors)
      {
        renderer->AddActor(actor);
      }
    });
  const labtest::Image image = labtest::grab(scene.window);
  labref::Lights lights;
  lights.directional.push_back(frontLight);
  int sampled = 0;
  for (int y = 20; y < labtest::featureHeight - 20; y += 9)
  {
    for (int x = 30; x < labtest::featureWidth - 30; x += 7)
    {
      const glm::dvec3 p = labtest::eyePoint(x, y);
      if (std::abs(p.x) > 0.98 || std::abs(p.y) > 0.98)
      {
        continue; // the quad's edge
      }
      labref::Material material;
      material.base = mapped(knots, (p.x - low) / (high - low)); // the world x is the eye x here
      material.spec = glm::dvec3(lablight::dataSpecular);
      const glm::dvec3 expected = labref::shade(p, { 0, 0, 1 }, material, lights, labref::Model::BlinnPhong);
      EXPECT_LE(labtest::offBy(image, x, y, expected), tolerance) << "at " << x << "," << y << ", s " << p.x;
      ++sampled;
    }
  }
  EXPECT_GT(sampled, 50);
}
}

TEST(DataColouring, GrayscaleKdFollowsTheScalarLinearly)
{
  expectColormapAsKd(lablight::Colormap::Grayscale, grayscale, -1, 1);
}

TEST(DataColouring, ViridisKdIsItsPublishedColours)
{
  expectColormapAsKd(lablight::Colormap::Viridis, viridis, -1, 1);
}

TEST(DataColouring, ARangeClampsTheColormap)
{
  expectColormapAsKd(lablight::Colormap::Viridis, viridis, -0.5, 0.5); // beyond it, the end colours
}
