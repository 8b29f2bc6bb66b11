// Many point lights (docs/lab-shading.md, "Many lights"): the culling radius against the contract's CPU
// reference, what the clusters leave out against the bound, and lab8 under 64 lights drawn
// with the clusters against every light everywhere.
#include "LabLightCulling.h"
#include "LabLightingReference.h"
#include "LabLights.h"
#include "LabScene.h"
#include "LabSceneBuilder.h"
#include "LabShading.h"
#include "LabTestSupport.h"
#include "LabTileGrid.h"
#include "vtkLabLightGrid.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <algorithm>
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

TEST(CullingBound, IsHalfAStepOf8BitOutput)
{
  EXPECT_DOUBLE_EQ(lablight::cullingThreshold({ 2.5, lablight::ColorSpace::Linear }), 0.5 / 255);
  EXPECT_DOUBLE_EQ(lablight::cullingThreshold({ 1, lablight::ColorSpace::SRGB }), 0.5 / 255 / 12.92);
}

// Where a light gives the most (N, L and V one direction, so N.L = k = 1), the contract's own
// reference gives what the bound says, at any distance.
TEST(CullingBound, TheReferenceGivesTheMostALightCanGive)
{
  int compared = 0;
  for (LightParameters light : boundCases())
  {
    for (double d : { 0.01, 0.5, 3.0, 40.0 })
    {
      const glm::dvec3 p(0, 0, -1);
      light.position = { 0, 0, -1 + d };
      labref::Lights lights;
      lights.point.push_back(light);
      const glm::dvec3 shaded = labref::shade(p, { 0, 0, 1 }, {}, lights, labref::Model::BlinnPhong);
      const double most = lablight::maxContribution(light, d, {});
      if (most < 1) // the reference clamps the colour at 1
      {
        EXPECT_NEAR(shaded.r, most, 1e-12);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 20);
}

// A camera's projection for a width x height image, row-major as vtkLabLightGrid takes it.
std::array<double, 16> projectionOf(vtkCamera* camera, int width, int height)
{
  vtkMatrix4x4* m = camera->GetProjectionTransformMatrix(double(width) / height, -1, 1);
  std::array<double, 16> out;
  std::copy(&m->Element[0][0], &m->Element[0][0] + 16, out.begin());
  return out;
}

// The clusters the shader finds a fragment at eye position p in, as LabLightingImpl.glsl does.
int clusterOf(
  const lablight::TileGrid& grid, const std::array<double, 16>& m, const glm::dvec3& p, int width, int height)
{
  double clip[4];
  for (int r = 0; r < 4; ++r)
  {
    clip[r] = m[r * 4] * p.x + m[r * 4 + 1] * p.y + m[r * 4 + 2] * p.z + m[r * 4 + 3];
  }
  const auto tile = [&grid](double ndc, int pixels, int tiles)
  { return int(std::clamp(std::floor((ndc * 0.5 + 0.5) * pixels / grid.tileSize), 0.0, tiles - 1.0)); };
  const int x = tile(clip[0] / clip[3], width, grid.tilesX), y = tile(clip[1] / clip[3], height, grid.tilesY);
  const double slice = std::floor(std::log(std::max(-p.z, 1e-30)) * grid.sliceScale + grid.sliceBias);
  const int s = int(std::clamp(slice, 0.0, grid.slices - 1.0));
  return (s * grid.tilesY + y) * grid.tilesX + x;
}

bool lists(const lablight::TileGrid& grid, int cluster, int light)
{
  const int first = int(grid.tiles[2 * cluster]);
  for (int j = 0; j < int(grid.tiles[2 * cluster + 1]); ++j)
  {
    if (int(grid.indices[first + j]) == light)
    {
      return true;
    }
  }
  return false;
}

// At random points of the view, what the fragment's cluster leaves out, at the points' own
// distances, adds up to under the bound; and the clusters leave out most of the lamps.
TEST(TileGrid, WhatAClusterLeavesOutAddsUpToUnderTheBound)
{
  constexpr int width = 500, height = 300;
  for (int kind : { 0, 1, 2 }) // perspective, parallel, perspective off its axis
  {
    for (const CullingBound bound : { CullingBound{}, CullingBound{ 2.5, lablight::ColorSpace::SRGB } })
    {
      vtkNew<vtkCamera> camera;
      camera->SetParallelProjection(kind == 1);
      camera->SetWindowCenter(kind == 2 ? 0.3 : 0, kind == 2 ? -0.2 : 0);
      camera->SetParallelScale(6);
      camera->SetClippingRange(0.5, 40);
      const auto projection = projectionOf(camera, width, height);
      std::mt19937 random(3);
      std::uniform_real_distribution<double> u(-1, 1);
      std::vector<LightParameters> lights;
      for (int i = 0; i < 60; ++i)
      {
        const glm::dvec3 p(12 * u(random), 7 * u(random), -16 + 14 * u(random));
        lights.push_back(lablight::pointLight(
          { p.x, p.y, p.z }, i % 10 == 9 ? ogre7 : lamp, { 0.6 + 0.4 * u(random), 0.5, 0.2 }, 0.05, 0.5));
      }
      lights.push_back(lablight::pointLight({ 0, 0, -0.3 }, ogre100, { 1, 1, 1 })); // at the eye
      lights.push_back(lablight::pointLight({ 0, 0, 30 }, lamp, { 1, 1, 1 }));      // behind it
      const lablight::TileGrid grid =
        lablight::buildTileGrid(lights, bound, projection, width, height, lablight::CullingMode::Tiles);
      EXPECT_EQ(grid.slices, lablight::depthSlices);
      const glm::dmat4 toEye = glm::inverse(glm::transpose(glm::make_mat4(projection.data())));
      const double threshold = lablight::cullingThreshold(bound);
      double most = 0;
      for (int sample = 0; sample < 20000; ++sample)
      {
        const glm::dvec4 eye = toEye * glm::dvec4(u(random), u(random), u(random), 1);
        const glm::dvec3 p = glm::dvec3(eye) / eye.w;
        const int cluster = clusterOf(grid, projection, p, width, height);
        double left = 0;
        for (size_t i = 0; i < lights.size(); ++i)
        {
          const lablight::Vec3& c = lights[i].position;
          left += lists(grid, cluster, int(i))
            ? 0.0
            : lablight::maxContribution(lights[i], glm::distance(p, glm::dvec3(c[0], c[1], c[2])), bound);
        }
        most = std::max(most, left);
        ASSERT_LT(left, threshold) << "camera " << kind << ", cluster " << cluster << " at " << p.x << " " << p.y << " "
                                   << p.z;
      }
      int listed = 0;
      for (size_t t = 0; t < grid.tiles.size(); t += 2)
      {
        listed += int(grid.tiles[t + 1]);
      }
      const double clusters = grid.tiles.size() / 2.0;
      // sRGB's bound with bright materials is 13 x 2.5^2.2 times finer: it keeps more.
      const double keep = bound.space == lablight::ColorSpace::Linear ? 1.0 / 6 : 2.0 / 3;
      EXPECT_LT(listed / clusters, keep * lights.size()) << "the clusters cull too little";
      EXPECT_GT(most, threshold / 4) << "the clusters cull too much of what they may";
      std::printf("camera %d: %.1f lights a cluster of %zu; most left out %.2g of %.2g\n", kind, listed / clusters,
        lights.size(), most, threshold);
    }
  }
}

// The most lights on the largest image lablight makes: the tiles grow so that every list fits.
TEST(TileGrid, HugeImagesUnderManyLightsGetLargerTiles)
{
  vtkNew<vtkCamera> camera;
  const std::vector<LightParameters> lights(
    lablight::maxPointLights, lablight::pointLight({ 0, 0, -5 }, { 1, 0, 0 }, { 1, 1, 1 })); // never fade
  const lablight::TileGrid grid =
    lablight::buildTileGrid(lights, {}, projectionOf(camera, 8192, 8192), 8192, 8192, lablight::CullingMode::Tiles);
  EXPECT_GT(grid.tileSize, lablight::tileSize);
  EXPECT_LE(grid.indices.size(), size_t(lablight::maxIndices));
  EXPECT_EQ(grid.tiles.back(), float(lablight::maxPointLights)) << "the last cluster lists every light";
}

// lab8 (its directional light kept) under 64 small lamps of finite range, in-process, drawn
// with each culling mode in turn.
struct Lab8
{
  vtkSmartPointer<vtkRenderWindow> window = labtest::startWindow(400, 225);
  vtkNew<vtkRenderer> renderer;

  explicit Lab8(lablight::ColorSpace space, bool shadows = false)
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
    scene.shadowsForAll = shadows;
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

// The clusters against the contract itself (=off, every light everywhere) within a step: what
// they leave out adds up to under 0.5/255 a channel of the output (in sRGB too), so 8-bit
// rounding moves some pixels by one.
void expectCulledAsUnculled(lablight::ColorSpace space)
{
  Lab8 lab8(space);
  ASSERT_TRUE(lab8.window);
  const labtest::Image tiles = lab8.render("tiles");
  const labtest::Image off = lab8.render("off");
  ASSERT_EQ(tiles.width, 400);
  EXPECT_GT(labtest::luminanceDeviation(tiles), 5.0) << "blank";
  EXPECT_LE(labtest::maxChannelDifference(tiles, off), 1);
  EXPECT_LT(labtest::fractionDifferent(tiles, off, 0), 0.05);
  std::printf("tiles against off: %g of the pixels differ\n", labtest::fractionDifferent(tiles, off, 0));
}

TEST(ManyLights, Lab8Under64LightsIsTheSameCulledWithinAStep)
{
  expectCulledAsUnculled(lablight::ColorSpace::Linear);
}

TEST(ManyLights, Lab8InSrgbUnder64LightsIsTheSameCulledWithinAStep)
{
  expectCulledAsUnculled(lablight::ColorSpace::SRGB);
}

// The grid is built for the scene's camera once, not again for each shadow map's camera nor
// each frame; a camera move builds it again.
TEST(ManyLights, TheGridIsBuiltOnlyWhenTheViewChanges)
{
  Lab8 lab8(lablight::ColorSpace::Linear, true);
  ASSERT_TRUE(lab8.window);
  vtkLabLightGrid* grid = vtkLabLightGrid::Of(lab8.renderer);
  labtest::grab(lab8.window);
  EXPECT_EQ(grid->GetBuilds(), 1);
  EXPECT_GT(labtest::luminanceDeviation(labtest::grab(lab8.window)), 5.0) << "blank";
  EXPECT_EQ(grid->GetBuilds(), 1);
  lab8.renderer->GetActiveCamera()->Azimuth(10);
  labtest::grab(lab8.window);
  EXPECT_EQ(grid->GetBuilds(), 2);
}
}
