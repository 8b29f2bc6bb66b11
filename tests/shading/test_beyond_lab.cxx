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
#include <string>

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

// An OBJ quad -1..1 at z = 0 facing +z in a new folder, Kd 0.7 0.6 0.5, Ks 1, Ns 32, with the
// texture coordinates of its corners `vts` (four "vt" lines), and its map: the MTL line
// `mapLine`, which names `image`, written beside it as `imageName`. Returns its one actor.
vtkSmartPointer<vtkActor> objQuad(const std::filesystem::path& folder, vtkImageData* image, const std::string& imageName,
  const std::string& mapLine, const std::string& vts)
{
  std::filesystem::create_directories(folder);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName((folder / imageName).string().c_str());
  writer->Write();
  std::ofstream(folder / "quad.mtl") << "newmtl m\nKd 0.7 0.6 0.5\nKs 1 1 1\nNs 32\n" << mapLine << "\n";
  std::ofstream(folder / "quad.obj") << "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n" << vts
                                     << "vn 0 0 1\nusemtl m\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
  vtkNew<vtkLabOBJImporter> importer;
  importer->SetFileName((folder / "quad.obj").string().c_str());
  importer->Update();
  EXPECT_EQ(importer->GetImportedActors().size(), 1u) << importer->GetErrorMessage();
  EXPECT_TRUE(importer->GetWarnings().empty());
  return importer->GetImportedActors().empty() ? nullptr : importer->GetImportedActors()[0];
}

// The feature quad with tangents along x (the way u runs), a uniform normal map and, unless
// `sign` is 0, every point's bitangent sign, drawn under one light; empty without a window.
Image normalMappedQuad(
  Shading shading, const labtest::Checker& map, const lablight::LightParameters& light, const glm::dvec3& kd, float sign = 0)
{
  labtest::FeatureScene scene = labtest::featureScene(shading,
    [&](vtkRenderer* r)
    {
      r->AddLight(lablight::makeLight(light));
      auto quad = labtest::featureQuad();
      vtkNew<vtkFloatArray> tangents, signs;
      tangents->SetNumberOfComponents(3);
      signs->SetName("BitangentSign");
      for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
      {
        tangents->InsertNextTuple3(1, 0, 0);
        signs->InsertNextValue(sign);
      }
      quad->GetPointData()->SetTangents(tangents);
      if (sign != 0)
      {
        quad->GetPointData()->AddArray(signs);
      }
      auto actor = labtest::featureActor(quad, kd);
      actor->GetProperty()->SetTexture("normalTex", labtest::makeCheckerTexture(map));
      r->AddActor(actor);
    });
  return scene.window ? labtest::grab(scene.window) : Image{};
}

// The actor drawn with the lab's mapper under one light; empty where there is no window.
Image litByOne(vtkActor* actor, const lablight::LightParameters& light)
{
  labtest::FeatureScene scene = labtest::featureScene(Shading::Lab,
    [&](vtkRenderer* r)
    {
      r->AddLight(lablight::makeLight(light));
      r->AddActor(actor);
    });
  return scene.window ? labtest::grab(scene.window) : Image{};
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
    const Image image = normalMappedQuad(shading, map, light, material.base);
    ASSERT_GT(image.width, 0);
    const int x = 70, y = 55;
    const glm::dvec3 p = labtest::eyePoint(x, y);
    const glm::dvec3 tilted = labref::shade(p, n, material, oneLightOf(light), labref::Model::BlinnPhong);
    const glm::dvec3 flat = labref::shade(p, { 0, 0, 1 }, material, oneLightOf(light), labref::Model::BlinnPhong);
    ASSERT_GT(glm::length(tilted - flat) * 255, 10.0) << "a tilt that shows";
    EXPECT_LE(labtest::offBy(image, x, y, tilted), tolerance) << labtest::shadingName(shading);
  }
}

// A normal map on mirrored texture coordinates: the point array BitangentSign -1 turns B
// from VTK's cross(N, T) to the way v runs, here -y, so a tilt along v goes that way; with
// the sign ignored it would go the other way.
TEST(BeyondTheLab, BitangentSignsTurnTheNormalMapsV)
{
  labtest::Checker map;
  map.even = map.odd = { 128, 210, 200 }; // a tilt towards +v
  const glm::dvec3 n = glm::normalize(glm::dvec3(map.even) / 255.0 * 2.0 - 1.0);
  const lablight::LightParameters light = lablight::directionalLight({ -0.6, -0.2, -1 }, { 0.8, 0.8, 0.8 });
  labref::Material material;
  material.base = { 0.7, 0.6, 0.5 };
  const glm::dvec3 turned = glm::normalize(glm::dvec3(n.x, -n.y, n.z)); // T +x, B -y
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image image = normalMappedQuad(shading, map, light, material.base, -1);
    ASSERT_GT(image.width, 0);
    const int x = 70, y = 55;
    const glm::dvec3 p = labtest::eyePoint(x, y);
    const glm::dvec3 expected = labref::shade(p, turned, material, oneLightOf(light), labref::Model::BlinnPhong);
    const glm::dvec3 ignored = labref::shade(p, n, material, oneLightOf(light), labref::Model::BlinnPhong);
    ASSERT_GT(glm::length(expected - ignored) * 255, 20.0) << "the sign shows";
    EXPECT_LE(labtest::offBy(image, x, y, expected), tolerance) << labtest::shadingName(shading);
  }
}

// An OBJ quad whose texture coordinates are mirrored (u runs along -x) with a norm map: the
// importer's tangents run along -x and its bitangent signs make B +y, the way v runs, on
// every pixel of the quad.
TEST(BeyondTheLab, MirroredObjTextureCoordinatesKeepTheNormalMapsTilt)
{
  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / ("lablight-mirrored-" + std::to_string(::getpid()));
  labtest::Checker map;
  map.even = map.odd = { 128, 210, 200 }; // a tilt towards +v
  const vtkSmartPointer<vtkActor> quad = objQuad(folder, vtkImageData::SafeDownCast(labtest::makeCheckerTexture(map)->GetInput()),
    "tilt.png", "norm tilt.png", "vt 1 0\nvt 0 0\nvt 0 1\nvt 1 1\n");
  ASSERT_TRUE(quad);
  const glm::dvec3 n = glm::normalize(glm::dvec3(map.even) / 255.0 * 2.0 - 1.0);
  const glm::dvec3 tilted = glm::normalize(glm::dvec3(-n.x, n.y, n.z)); // T -x, B +y
  const glm::dvec3 ignored = glm::normalize(glm::dvec3(-n.x, -n.y, n.z));
  const lablight::LightParameters light = lablight::directionalLight({ -0.6, -0.2, -1 }, { 0.8, 0.8, 0.8 });
  labref::Material material;
  material.base = { 0.7, 0.6, 0.5 };
  const Image image = litByOne(quad, light);
  ASSERT_GT(image.width, 0);
  const glm::dvec3 p = labtest::eyePoint(70, 55);
  ASSERT_GT(glm::length(labref::shade(p, tilted, material, oneLightOf(light), labref::Model::BlinnPhong) -
              labref::shade(p, ignored, material, oneLightOf(light), labref::Model::BlinnPhong)) *
      255,
    20.0)
    << "the sign shows";
  EXPECT_GE(labtest::shareOfQuadWithin(image, tolerance,
              [&](glm::dvec3 q) { return labref::shade(q, tilted, material, oneLightOf(light), labref::Model::BlinnPhong); }),
    0.99);
  std::filesystem::remove_all(folder);
}

// A greyscale bump map is a height map: an OBJ quad whose map_Bump rises steadily in u
// shades like the normal tilted by its slope, -bm 2 times 1/7 a texel here.
TEST(BeyondTheLab, HeightMapTiltsTheNormal)
{
  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / ("lablight-height-" + std::to_string(::getpid()));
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
  const vtkSmartPointer<vtkActor> quad =
    objQuad(folder, ramp, "ramp.png", "bump -bm 2 ramp.png", "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n");
  ASSERT_TRUE(quad);
  // The normal map's texel as the importer encodes it: -bm 2 times the central difference,
  // half of the 73 levels (of 255) between a texel's two neighbours.
  const double slope = 2 * (std::lround(2 / 7.0 * 255) / 255.0) / 2;
  glm::dvec3 n = glm::normalize(glm::dvec3(-slope, 0, 1));
  n = glm::normalize(glm::round((n + 1.0) / 2.0 * 255.0) / 255.0 * 2.0 - 1.0);
  const lablight::LightParameters light = lablight::directionalLight({ -0.6, -0.2, -1 }, { 0.8, 0.8, 0.8 });
  labref::Material material;
  material.base = { 0.7, 0.6, 0.5 };
  const Image image = litByOne(quad, light);
  ASSERT_GT(image.width, 0);
  const int x = 70, y = 55; // u about 0.45: inside, where the slope is the same
  const glm::dvec3 p = labtest::eyePoint(x, y);
  const glm::dvec3 tilted = labref::shade(p, n, material, oneLightOf(light), labref::Model::BlinnPhong);
  ASSERT_GT(
    glm::length(tilted - labref::shade(p, { 0, 0, 1 }, material, oneLightOf(light), labref::Model::BlinnPhong)) * 255,
    6.0);
  EXPECT_LE(labtest::offBy(image, x, y, tilted), tolerance);
  std::filesystem::remove_all(folder);
}
