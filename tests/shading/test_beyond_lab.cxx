// The contract's extensions beyond the lab (lab8-lighting.md, "Beyond the lab") against the
// CPU reference: spot lights, so far.
#include "LabFeatureScene.h"
#include "LabLights.h"

#include <vtkActor.h>
#include <vtkLight.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <cmath>

using labtest::Image;
using labtest::Shading;

namespace
{
constexpr double tolerance = 2.0;

// The pixel whose ray meets the quad nearest to (x, 0) in world coordinates, on the row
// through the centre (rows are symmetric: y = 0 between the two middle rows).
int columnAt(double worldX)
{
  const double halfWidth =
    5 * std::tan(glm::radians(labtest::featureViewAngle / 2)) * labtest::featureWidth / labtest::featureHeight;
  return int(std::lround((worldX / halfWidth + 1) / 2 * labtest::featureWidth - 0.5));
}
}

// A spot light over the quad whose cones cross it: inside the inner cone, in the soft band,
// and outside the outer cone, where only its ambient term is left.
TEST(BeyondTheLab, SpotLightCones)
{
  // At 2 above the quad, pointing down at it: the inner cone reaches r = 0.44, the outer 0.63.
  const lablight::LightParameters spot =
    lablight::spotLight({ 0, 0, 2 }, { 0, 0, -1 }, 12.5, 17.5, { 1, 0.09, 0.032 }, { 1, 0.9, 0.7 });
  labref::Lights eye;
  eye.spot.push_back(spot);
  eye.spot[0].position = { 0, 0, -3 }; // the camera is at (0, 0, 5) looking down -z
  labref::Material material;
  material.base = { 0.8, 0.7, 0.6 };
  const int y = labtest::featureHeight / 2;
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    labtest::FeatureScene scene = labtest::featureScene(shading,
      [&](vtkRenderer* r)
      {
        r->AddLight(lablight::makeLight(spot));
        r->AddActor(labtest::featureActor(labtest::featureQuad(), material.base));
      });
    ASSERT_TRUE(scene.window);
    const Image image = labtest::grab(scene.window);
    double previous = 1e9;
    for (double r : { 0.1, 0.5, 0.56, 0.8 }) // inside, the band twice, outside
    {
      const int x = columnAt(r);
      const glm::dvec3 p = labtest::eyePoint(x, y);
      const glm::dvec3 expected = labref::shade(p, { 0, 0, 1 }, material, eye, labref::Model::BlinnPhong);
      EXPECT_LE(labtest::offBy(image, x, y, expected), tolerance)
        << labtest::shadingName(shading) << " at r = " << r << " (pixel " << x << ")";
      EXPECT_LT(expected.r, previous) << "the reference dims outwards";
      previous = expected.r;
    }
  }
}
