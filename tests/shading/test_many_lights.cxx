// Many point lights (README, "Many lights"): the culling radius against the contract's CPU
// reference, the tiles a light's sphere reaches, and lab8 under 64 lights drawn with the
// tiles against every light listed everywhere, pixel for pixel.
#include "LabLightCulling.h"
#include "LabLightingReference.h"
#include "LabLights.h"
#include "LabScene.h"
#include "LabSceneBuilder.h"
#include "LabShading.h"
#include "LabTestSupport.h"
#include "LabTileGrid.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace
{
using lablight::CullingBound;
using lablight::LightParameters;

const lablight::Attenuation ogre7{ 1, 0.7, 1.8 };
const lablight::Attenuation ogre100{ 1, 0.045, 0.0075 };
const lablight::Attenuation lamp{ 1, 0, 2000 };

std::vector<LightParameters> boundCases()
{
  std::vector<LightParameters> lights;
  for (const auto& k : { ogre7, ogre100, lamp, lablight::labExampleAttenuation, lablight::Attenuation{ 1, 0.5, 0 } })
  {
    for (double colour : { 0.3, 1.0, 40.0 })
    {
      lights.push_back(lablight::pointLight({ 0, 0, 0 }, k, { colour, colour / 2, 0 }, 0.2, 0.5));
    }
  }
  return lights;
}

TEST(CullingRadius, AtTheRadiusTheMostALightGivesIsTheThreshold)
{
  for (const LightParameters& light : boundCases())
  {
    for (const CullingBound bound : { CullingBound{}, CullingBound{ 2.5, lablight::ColorSpace::SRGB, 64 },
           CullingBound{ 1, lablight::ColorSpace::Linear, 256 } })
    {
      const double r = lablight::cullingRadius(light, bound);
      const double threshold = lablight::cullingThreshold(bound);
      ASSERT_TRUE(r > 0 && std::isfinite(r));
      EXPECT_LE(lablight::maxContribution(light, r, bound), threshold * (1 + 1e-12));
      EXPECT_GT(lablight::maxContribution(light, 0.999 * r, bound), threshold);
    }
  }
  EXPECT_DOUBLE_EQ(lablight::cullingThreshold({ 1, lablight::ColorSpace::Linear, 64 }), 0.5 / 255 / 64);
  EXPECT_DOUBLE_EQ(lablight::cullingThreshold({ 1, lablight::ColorSpace::SRGB, 1 }), 0.5 / 255 / 12.92);
}

// Where a light gives the most (N, L and V one direction, so N.L = k = 1), the contract's own
// reference gives what the bound says: just inside the radius more than the threshold.
TEST(CullingRadius, JustInsideItTheReferenceGivesWhatTheBoundSays)
{
  const CullingBound bound{ 1, lablight::ColorSpace::Linear, 16 };
  for (LightParameters light : boundCases())
  {
    const double d = 0.99 * lablight::cullingRadius(light, bound);
    const glm::dvec3 p(0, 0, -1);
    light.position = { 0, 0, -1 + d };
    labref::Lights lights;
    lights.point.push_back(light);
    const glm::dvec3 shaded = labref::shade(p, { 0, 0, 1 }, {}, lights, labref::Model::BlinnPhong);
    EXPECT_NEAR(shaded.r, lablight::maxContribution(light, d, bound), 1e-12);
    EXPECT_GT(shaded.r, lablight::cullingThreshold(bound));
  }
}

TEST(CullingRadius, LightsThatDoNotFadeAreNeverCulledAndTooFaintOnesAlways)
{
  const LightParameters steady = lablight::pointLight({ 0, 0, 0 }, { 1, 0, 0 }, { 0.01, 0.01, 0.01 });
  EXPECT_TRUE(std::isinf(lablight::cullingRadius(steady, {})));
  const LightParameters faint = lablight::pointLight({ 0, 0, 0 }, { 1e6, 0, 1 });
  EXPECT_EQ(lablight::cullingRadius(faint, {}), 0.0);
}

// A camera's projection for a width x height image, row-major as vtkLabLightGrid takes it.
std::array<double, 16> projectionOf(vtkCamera* camera, int width, int height)
{
  vtkMatrix4x4* m = camera->GetProjectionTransformMatrix(double(width) / height, -1, 1);
  std::array<double, 16> out;
  std::copy(&m->Element[0][0], &m->Element[0][0] + 16, out.begin());
  return out;
}

std::vector<float> sphere(const glm::dvec3& centre, double radius)
{
  return { float(centre.x), float(centre.y), float(centre.z), float(radius), 1, 1, 1, 0.2f, 1, 0, 1, 0.5f };
}

bool lists(const lablight::TileGrid& grid, int tile, int light)
{
  const int first = int(grid.tiles[2 * tile]);
  for (int j = 0; j < int(grid.tiles[2 * tile + 1]); ++j)
  {
    if (int(grid.indices[first + j]) == light)
    {
      return true;
    }
  }
  return false;
}

// Points inside each sphere, projected as the shader does: their tile must list its light;
// and a small sphere leaves most tiles out.
TEST(TileGrid, EveryPixelASphereReachesListsItsLight)
{
  constexpr int width = 500, height = 300;
  for (int kind : { 0, 1, 2 }) // perspective, parallel, perspective off its axis
  {
    vtkNew<vtkCamera> camera;
    camera->SetParallelProjection(kind == 1);
    camera->SetWindowCenter(kind == 2 ? 0.3 : 0, kind == 2 ? -0.2 : 0);
    camera->SetParallelScale(6);
    camera->SetClippingRange(0.1, 100);
    const auto projection = projectionOf(camera, width, height);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<float> lights;
    std::vector<glm::dvec4> spheres;
    for (int i = 0; i < 40; ++i)
    {
      const glm::dvec4 s(12 * u(random), 7 * u(random), -16 + 14 * u(random), 0.3 + std::abs(2 * u(random)));
      spheres.push_back(s);
      const std::vector<float> texels = sphere(glm::dvec3(s), s.w);
      lights.insert(lights.end(), texels.begin(), texels.end());
    }
    const lablight::TileGrid grid =
      lablight::buildTileGrid(lights, projection, width, height, lablight::CullingMode::Tiles);
    const int tiles = grid.tilesX * grid.tilesY;
    int listed = 0;
    for (size_t i = 0; i < spheres.size(); ++i)
    {
      for (int sample = 0; sample < 400; ++sample)
      {
        const glm::dvec3 p =
          glm::dvec3(spheres[i]) + 0.999 * spheres[i].w * glm::normalize(glm::dvec3(u(random), u(random), u(random)));
        double clip[4];
        for (int r = 0; r < 4; ++r)
        {
          clip[r] =
            projection[r * 4] * p.x + projection[r * 4 + 1] * p.y + projection[r * 4 + 2] * p.z + projection[r * 4 + 3];
        }
        const double x = (clip[0] / clip[3] * 0.5 + 0.5) * width / grid.tileSize;
        const double y = (clip[1] / clip[3] * 0.5 + 0.5) * height / grid.tileSize;
        if (clip[3] <= 0 || x < 0 || y < 0 || x >= grid.tilesX || y >= grid.tilesY)
        {
          continue; // off the screen
        }
        ASSERT_TRUE(lists(grid, int(y) * grid.tilesX + int(x), int(i)))
          << "sphere " << i << " reaches tile " << int(x) << ", " << int(y) << " that does not list it";
      }
    }
    for (int t = 0; t < tiles; ++t)
    {
      listed += int(grid.tiles[2 * t + 1]);
    }
    EXPECT_LT(listed, tiles * int(spheres.size()) / 4) << "the tiles cull too little";
  }
}

TEST(TileGrid, ASphereReachingBehindTheEyeCoversEveryTileAndOneBehindItNone)
{
  vtkNew<vtkCamera> camera;
  const auto projection = projectionOf(camera, 320, 200);
  std::vector<float> lights = sphere({ 0, 0, -0.5 }, 1.0);
  const std::vector<float> behind = sphere({ 3, 0, 4 }, 1.0);
  lights.insert(lights.end(), behind.begin(), behind.end());
  const lablight::TileGrid grid = lablight::buildTileGrid(lights, projection, 320, 200, lablight::CullingMode::Tiles);
  for (int t = 0; t < grid.tilesX * grid.tilesY; ++t)
  {
    EXPECT_TRUE(lists(grid, t, 0));
    EXPECT_FALSE(lists(grid, t, 1));
  }
}

// The most lights on the largest image lablight makes: the tiles grow so that every list fits.
TEST(TileGrid, HugeImagesUnderManyLightsGetLargerTiles)
{
  vtkNew<vtkCamera> camera;
  std::vector<float> lights;
  for (int i = 0; i < lablight::maxPointLights; ++i)
  {
    const std::vector<float> texels = sphere({ 0, 0, -5 }, 1e30);
    lights.insert(lights.end(), texels.begin(), texels.end());
  }
  const lablight::TileGrid grid =
    lablight::buildTileGrid(lights, projectionOf(camera, 8192, 8192), 8192, 8192, lablight::CullingMode::Tiles);
  EXPECT_GT(grid.tileSize, lablight::tileSize);
  EXPECT_LE(grid.indices.size(), size_t(lablight::maxIndices));
  EXPECT_EQ(grid.tiles.back(), float(lablight::maxPointLights)) << "the last tile lists every light";
}

// lab8 (its directional light kept) under 64 small lamps of finite range, in-process, drawn
// with each culling mode in turn.
struct Lab8
{
  vtkSmartPointer<vtkRenderWindow> window = labtest::startWindow(400, 225);
  vtkNew<vtkRenderer> renderer;

  explicit Lab8(lablight::ColorSpace space)
  {
    if (!window)
    {
      return;
    }
    window->AddRenderer(renderer);
    lablight::Scene scene = lablight::loadScene(labtest::sourcePath("data/scenes/lab8.json"));
    std::vector<LightParameters> lights{ scene.lights->front() };
    std::mt19937 random(8);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 64; ++i)
    {
      lights.push_back(lablight::pointLight({ -10 + 20 * u(random), 0.1 + 1.4 * u(random), -10 + 16 * u(random) }, lamp,
        { 0.2 + 0.8 * u(random), 0.2 + 0.8 * u(random), 0.2 + 0.8 * u(random) }, 0.05, 0.5));
    }
    scene.lights = lights;
    scene.colorSpace = space;
    lablight::buildScene(scene, renderer, lablight::quietImport());
    lablight::placeCamera(scene.camera, renderer);
  }

  labtest::Image render(const char* culling)
  {
    setenv("LABLIGHT_LIGHT_CULLING", culling, 1);
    labtest::Image image = labtest::grab(window);
    unsetenv("LABLIGHT_LIGHT_CULLING");
    return image;
  }
};

// Tiles against every light everywhere (=cut) pixel for pixel; against the contract itself
// (=off, no light cut) within a step: what was cut adds up to under 0.5/255 a channel of
// the output (in sRGB too), so 8-bit rounding moves some pixels by one.
void expectCulledAsUnculled(lablight::ColorSpace space)
{
  Lab8 lab8(space);
  ASSERT_TRUE(lab8.window);
  const labtest::Image tiles = lab8.render("tiles");
  const labtest::Image cut = lab8.render("cut");
  const labtest::Image off = lab8.render("off");
  ASSERT_EQ(tiles.width, 400);
  EXPECT_GT(labtest::luminanceDeviation(tiles), 5.0) << "blank";
  EXPECT_EQ(labtest::maxChannelDifference(tiles, cut), 0);
  EXPECT_LE(labtest::maxChannelDifference(tiles, off), 1);
  EXPECT_LT(labtest::fractionDifferent(tiles, off, 0), 0.05);
  std::printf("tiles against off: %g of the pixels differ\n", labtest::fractionDifferent(tiles, off, 0));
}

TEST(ManyLights, Lab8Under64LightsIsTheSameCulledByTilesPixelForPixel)
{
  expectCulledAsUnculled(lablight::ColorSpace::Linear);
}

TEST(ManyLights, Lab8InSrgbUnder64LightsIsTheSameCulledByTilesPixelForPixel)
{
  expectCulledAsUnculled(lablight::ColorSpace::SRGB);
}
}
