// The contract's extensions beyond the lab (lab8-lighting.md, "Beyond the lab") against the
// CPU reference: spot lights, emission, cut-outs and the sRGB colour space.
#include "LabCheckerTexture.h"
#include "LabFeatureScene.h"
#include "LabLights.h"
#include "LabShading.h"
#include "vtkLabPolyDataMapper.h"
#include "vtkLabShading.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLabOBJImporter.h>
#include <vtkLight.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <unistd.h>

using labtest::Image;
using labtest::Shading;

namespace
{
constexpr double tolerance = 2.0;

labref::Lights oneLightOf(const lablight::LightParameters& light)
{
  labref::Lights lights;
  lights.directional.push_back(light);
  return lights;
}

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

// Ke is added once, after the lights, before the clamp: alone (no light on) and with a light.
TEST(BeyondTheLab, Emission)
{
  const double ke[3] = { 0.3, 0.1, 0.05 };
  const lablight::LightParameters light = lablight::directionalLight({ -0.2, -0.3, -1 }, { 0.5, 0.5, 0.5 });
  labref::Material material;
  material.base = { 0.4, 0.5, 0.6 };
  for (bool lit : { false, true })
  {
    for (Shading shading : { Shading::Lab, Shading::Attached })
    {
      labtest::FeatureScene scene = labtest::featureScene(shading,
        [&](vtkRenderer* r)
        {
          if (lit)
          {
            r->AddLight(lablight::makeLight(light));
          }
          auto actor = labtest::featureActor(labtest::featureQuad(), material.base);
          vtkLabShading::SetEmission(actor->GetProperty(), ke);
          r->AddActor(actor);
        });
      ASSERT_TRUE(scene.window);
      const Image image = labtest::grab(scene.window);
      const int x = 60, y = 50;
      labref::Lights lights;
      if (lit)
      {
        lights.directional.push_back(light);
      }
      const glm::dvec3 unclamped =
        labref::shade(labtest::eyePoint(x, y), { 0, 0, 1 }, material, lights, labref::Model::BlinnPhong);
      const glm::dvec3 expected = glm::min(unclamped + glm::dvec3(ke[0], ke[1], ke[2]), glm::dvec3(1.0));
      EXPECT_LE(labtest::offBy(image, x, y, expected), tolerance)
        << labtest::shadingName(shading) << (lit ? " with a light" : " alone");
    }
  }
}

// A checker map_Kd with alpha 0 in half its cells: those cells show the background exactly.
TEST(BeyondTheLab, CutOutsShowTheBackground)
{
  labtest::Checker checker;
  checker.cells = 4;
  checker.even = { 200, 150, 100 };
  checker.odd = { 90, 160, 220 };
  checker.oddAlpha = 0;
  const glm::dvec3 background(0.2, 0.3, 0.4);
  const lablight::LightParameters light = lablight::directionalLight({ 0, 0, -1 }, { 0.6, 0.6, 0.6 });
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    labtest::FeatureScene scene = labtest::featureScene(shading,
      [&](vtkRenderer* r)
      {
        r->SetBackground(background.x, background.y, background.z);
        r->AddLight(lablight::makeLight(light));
        auto actor = labtest::featureActor(labtest::featureQuad(), glm::dvec3(1.0));
        actor->GetProperty()->SetTexture("diffuseTexture", labtest::makeCheckerTexture(checker));
        actor->ForceOpaqueOn(); // d = 1: opaque, as the importer makes it
        r->AddActor(actor);
      });
    ASSERT_TRUE(scene.window);
    const Image image = labtest::grab(scene.window);
    int cut = 0, kept = 0;
    for (int y = 20; y < labtest::featureHeight - 20; y += 3)
    {
      for (int x = 40; x < labtest::featureWidth - 40; x += 3)
      {
        const glm::dvec3 p = labtest::eyePoint(x, y);
        const glm::dvec2 uv((p.x + 1) / 2, (p.y + 1) / 2);
        if (std::abs(p.x) > 0.95 || std::abs(p.y) > 0.95 || checker.nearBorder(uv, 0.1))
        {
          continue;
        }
        const glm::dvec3 texel = checker.texel(uv);
        if (texel == glm::dvec3(checker.odd) / 255.0)
        {
          ++cut;
          EXPECT_LE(labtest::offBy(image, x, y, background), 0.5) << labtest::shadingName(shading);
        }
        else
        {
          ++kept;
          labref::Material material;
          material.base = texel;
          EXPECT_LE(labtest::offBy(image, x, y,
                      labref::shade(p, { 0, 0, 1 }, material, oneLightOf(light), labref::Model::BlinnPhong)),
            tolerance)
            << labtest::shadingName(shading);
        }
      }
    }
    EXPECT_GT(cut, 40);
    EXPECT_GT(kept, 40);
  }
}

// srgb: Kd and the light's colour decoded, the clamped sum encoded (the formula, by hand).
TEST(BeyondTheLab, SRGBColourSpace)
{
  const auto decode = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  const auto encode = [](double c) { return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1 / 2.4) - 0.055; };
  const glm::dvec3 kd(0.5, 0.25, 0.75), colour(0.9, 0.8, 0.7);
  const lablight::LightParameters light =
    lablight::directionalLight({ -0.2, -0.3, -1 }, { colour.x, colour.y, colour.z });
  labtest::FeatureScene scene = labtest::featureScene(Shading::Lab,
    [&](vtkRenderer* r)
    {
      r->AddLight(lablight::makeLight(light));
      r->AddActor(labtest::featureActor(labtest::featureQuad(), kd));
    });
  ASSERT_TRUE(scene.window);
  lablight::setLabLook(scene.renderer, { lablight::ShadingModel::BlinnPhong, true, lablight::ColorSpace::SRGB });
  const Image image = labtest::grab(scene.window);
  labref::Material material;
  material.base = glm::dvec3(decode(kd.x), decode(kd.y), decode(kd.z));
  material.spec = glm::dvec3(decode(1.0));
  lablight::LightParameters linear = light;
  linear.colour = { decode(colour.x), decode(colour.y), decode(colour.z) };
  const int x = 70, y = 55;
  const glm::dvec3 c =
    labref::shade(labtest::eyePoint(x, y), { 0, 0, 1 }, material, oneLightOf(linear), labref::Model::BlinnPhong);
  const glm::dvec3 expected(encode(c.x), encode(c.y), encode(c.z));
  EXPECT_LE(labtest::offBy(image, x, y, expected), tolerance);
  // And not the linear colour space's answer.
  material.base = kd;
  material.spec = glm::dvec3(1.0);
  EXPECT_GT(
    labtest::offBy(image, x, y,
      labref::shade(labtest::eyePoint(x, y), { 0, 0, 1 }, material, oneLightOf(light), labref::Model::BlinnPhong)),
    10);
}

// A uniform normal map tilting the quad's normal 30 degrees about its v axis: the quad
// shades like the tilted normal (VTK's normal-map code, from the mesh's tangents, feeds the
// lab's lighting).
TEST(BeyondTheLab, NormalMapTiltsTheNormal)
{
  labtest::Checker map;
  map.even = map.odd = { 191, 128, 238 }; // (sin 30, 0, cos 30) as a texel, (n + 1) / 2
  const glm::dvec3 n = glm::normalize(glm::dvec3(map.even) / 255.0 * 2.0 - 1.0);
  const lablight::LightParameters light = lablight::directionalLight({ -0.6, -0.2, -1 }, { 0.8, 0.8, 0.8 });
  labref::Material material;
  material.base = { 0.7, 0.6, 0.5 };
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    labtest::FeatureScene scene = labtest::featureScene(shading,
      [&](vtkRenderer* r)
      {
        r->AddLight(lablight::makeLight(light));
        auto quad = labtest::featureQuad();
        vtkNew<vtkFloatArray> tangents; // u increases along x on the feature quad
        tangents->SetNumberOfComponents(3);
        for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
        {
          tangents->InsertNextTuple3(1, 0, 0);
        }
        quad->GetPointData()->SetTangents(tangents);
        auto actor = labtest::featureActor(quad, material.base);
        actor->GetProperty()->SetTexture("normalTex", labtest::makeCheckerTexture(map));
        r->AddActor(actor);
      });
    ASSERT_TRUE(scene.window);
    const Image image = labtest::grab(scene.window);
    const int x = 70, y = 55;
    const glm::dvec3 p = labtest::eyePoint(x, y);
    const glm::dvec3 tilted = labref::shade(p, n, material, oneLightOf(light), labref::Model::BlinnPhong);
    const glm::dvec3 flat = labref::shade(p, { 0, 0, 1 }, material, oneLightOf(light), labref::Model::BlinnPhong);
    ASSERT_GT(glm::length(tilted - flat) * 255, 10.0) << "a tilt that shows";
    EXPECT_LE(labtest::offBy(image, x, y, tilted), tolerance) << labtest::shadingName(shading);
  }
}

// A greyscale bump map is a height map: an OBJ quad whose map_Bump rises steadily in u
// shades like the normal tilted by its slope, -bm 2 times 1/7 a texel here.
TEST(BeyondTheLab, HeightMapTiltsTheNormal)
{
  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / ("lablight-height-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  vtkNew<vtkImageData> ramp;
  ramp->SetDimensions(8, 8, 1);
  ramp->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 8; ++x)
    {
      *static_cast<std::uint8_t*>(ramp->GetScalarPointer(x, y, 0)) = std::uint8_t(std::lround(x / 7.0 * 255));
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(ramp);
  writer->SetFileName((folder / "ramp.png").string().c_str());
  writer->Write();
  std::ofstream(folder / "quad.mtl") << "newmtl m\nKd 0.7 0.6 0.5\nKs 1 1 1\nNs 32\nbump -bm 2 ramp.png\n";
  std::ofstream(folder / "quad.obj") << "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl m\n"
                                        "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
  vtkNew<vtkLabOBJImporter> importer;
  importer->SetFileName((folder / "quad.obj").string().c_str());
  importer->Update();
  ASSERT_EQ(importer->GetImportedActors().size(), 1u) << importer->GetErrorMessage();
  EXPECT_TRUE(importer->GetWarnings().empty());
  // The normal map's texel as the importer encodes it: -bm 2 times the central difference,
  // half of the 73 levels (of 255) between a texel's two neighbours.
  const double slope = 2 * (std::lround(2 / 7.0 * 255) / 255.0) / 2;
  glm::dvec3 n = glm::normalize(glm::dvec3(-slope, 0, 1));
  n = glm::normalize(glm::round((n + 1.0) / 2.0 * 255.0) / 255.0 * 2.0 - 1.0);
  const lablight::LightParameters light = lablight::directionalLight({ -0.6, -0.2, -1 }, { 0.8, 0.8, 0.8 });
  labref::Material material;
  material.base = { 0.7, 0.6, 0.5 };
  labtest::FeatureScene scene = labtest::featureScene(Shading::Lab,
    [&](vtkRenderer* r)
    {
      r->AddLight(lablight::makeLight(light));
      r->AddActor(importer->GetImportedActors()[0]);
    });
  ASSERT_TRUE(scene.window);
  const Image image = labtest::grab(scene.window);
  const int x = 70, y = 55; // u about 0.45: inside, where the slope is the same
  const glm::dvec3 p = labtest::eyePoint(x, y);
  const glm::dvec3 tilted = labref::shade(p, n, material, oneLightOf(light), labref::Model::BlinnPhong);
  ASSERT_GT(
    glm::length(tilted - labref::shade(p, { 0, 0, 1 }, material, oneLightOf(light), labref::Model::BlinnPhong)) * 255,
    6.0);
  EXPECT_LE(labtest::offBy(image, x, y, tilted), tolerance);
  std::filesystem::remove_all(folder);
}
