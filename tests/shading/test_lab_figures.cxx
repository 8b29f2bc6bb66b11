// The lab's figures as image baselines (tests/baselines/): flat base colour under a point
// light, with diffuse maps, without and with specular maps, and Phong beside Blinn-Phong.
// A missing or different baseline fails the test and leaves the rendering in
// build/test-output/ to be looked at (and copied in, when it is right).
#include "LabCheckerTexture.h"
#include "LabLights.h"
#include "LabReference.h"
#include "LabRender.h"
#include "LabSnapshot.h"
#include "LabTestSupport.h"
#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkTexturedSphereSource.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace
{
constexpr int width = 480;
constexpr int height = 270;

enum class Maps
{
  None,
  Diffuse,
  DiffuseAndSpecular,
};

// The nanosuit's flat orange, and checkers standing in for its texture maps.
const labtest::Checker diffuseChecker{ 8, { 230, 120, 30 }, { 60, 70, 90 } };
const labtest::Checker specularChecker{ 2, { 255, 255, 255 }, { 0, 0, 0 } }; // shiny and matte quarters

vtkSmartPointer<vtkActor> labActor(vtkAlgorithm* source, lablight::ShadingModel model)
{
  vtkNew<vtkLabPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetShadingModel(model);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetDiffuseColor(1.0, 0.55, 0.15);
  actor->GetProperty()->SetSpecularColor(1, 1, 1);
  actor->GetProperty()->SetSpecular(1.0);
  actor->GetProperty()->SetSpecularPower(32);
  return actor;
}

// Spheres scattered about, under one point light (homework 4: the falloff shows); a shiny
// light (specular strength 1) makes the specular maps' effect plain.
vtkSmartPointer<vtkRenderer> spheresUnderAPointLight(Maps maps, double specular = lablight::defaultSpecularStrength)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  sphere->SetRadius(0.8);
  for (int i = -2; i <= 2; ++i)
  {
    for (int j = -1; j <= 1; ++j)
    {
      auto actor = labActor(sphere, lablight::ShadingModel::BlinnPhong);
      actor->SetPosition(2.2 * i, 0.0, 2.2 * j);
      if (maps != Maps::None)
      {
        actor->GetProperty()->SetDiffuseColor(1, 1, 1);
        actor->GetProperty()->SetTexture("diffuseTexture", labtest::makeCheckerTexture(diffuseChecker));
      }
      if (maps == Maps::DiffuseAndSpecular)
      {
        actor->GetProperty()->SetTexture("specularTexture", labtest::makeCheckerTexture(specularChecker));
      }
      renderer->AddActor(actor);
    }
  }
  renderer->AddLight(lablight::makePointLight({ 0.0, 3.0, 0.5 }, lablight::attenuationForRange(50).preset.attenuation,
    { 1, 1, 1 }, lablight::defaultAmbientStrength, specular));
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 8, 12);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange();
  return renderer;
}

// A floor at low shininess under a low point light: Phong's highlight ends in a hard edge.
vtkSmartPointer<vtkRenderer> floorUnderALowLight(lablight::ShadingModel model, double left, double right)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(left, 0, right, 1);
  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(-4, 0, -4);
  floor->SetPoint1(4, 0, -4);
  floor->SetPoint2(-4, 0, 4);
  auto actor = labActor(floor, model);
  actor->GetProperty()->SetDiffuseColor(0.15, 0.15, 0.2);
  actor->GetProperty()->SetSpecularPower(1);
  renderer->AddActor(actor);
  renderer->AddLight(lablight::makePointLight({ 0.0, 0.3, -1.5 }, lablight::attenuationForRange(20).preset.attenuation,
    { 1, 1, 1 }, lablight::defaultAmbientStrength, 1.0));
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 3, 5);
  camera->SetFocalPoint(0, 0, -1);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange();
  return renderer;
}

// Compared as lablight --reference compares (LabReference.h), with the pixels metric: all
// three backends rasterise with the same llvmpipe and agree pixel for pixel, so 0.1% of
// pixels off by more than 2/255 only forgives a few edge pixels.
void expectMatchesBaseline(const std::string& name, const std::vector<vtkSmartPointer<vtkRenderer>>& renderers)
{
  auto window = labtest::startWindow(width, height);
  ASSERT_TRUE(window);
  for (const auto& renderer : renderers)
  {
    window->AddRenderer(renderer);
  }
  ASSERT_GT(labtest::luminanceDeviation(labtest::grab(window)), 5.0) << "the image is blank";
  const vtkSmartPointer<vtkImageData> image = lablight::snapshot(window);

  const std::string baseline = labtest::sourcePath("tests/baselines/" + name + ".png");
  std::filesystem::create_directories(labtest::binaryPath("test-output"));
  const std::string output =
    labtest::binaryPath("test-output/" + name + "." + lablight::backendName(labtest::backendUnderTest()));
  const lablight::ReferenceComparison comparison =
    lablight::compareWithReference(image, baseline, { lablight::Metric::Pixels, 0.001, 2 });
  if (!comparison.matches)
  {
    EXPECT_EQ(lablight::writePngFile(output + ".png", image), "");
    if (comparison.difference)
    {
      EXPECT_EQ(lablight::writePngFile(output + ".diff.png", comparison.difference), "");
    }
  }
  ASSERT_FALSE(comparison.baselineMissing)
    << "no baseline " << baseline << ": look at " << output << ".png and copy it there";
  EXPECT_TRUE(comparison.matches) << name << ": " << 100 * comparison.error << "% of pixels differ "
                                  << comparison.problem << "; see " << output << ".png and .diff.png";
}
}

TEST(LabFigures, FlatBaseColourUnderAPointLight)
{
  expectMatchesBaseline("point-light-flat", { spheresUnderAPointLight(Maps::None) });
}

TEST(LabFigures, DiffuseMaps)
{
  expectMatchesBaseline("diffuse-maps", { spheresUnderAPointLight(Maps::Diffuse) });
}

TEST(LabFigures, WithoutAndWithSpecularMaps)
{
  expectMatchesBaseline("specular-maps-without", { spheresUnderAPointLight(Maps::Diffuse, 1.0) });
  expectMatchesBaseline("specular-maps-with", { spheresUnderAPointLight(Maps::DiffuseAndSpecular, 1.0) });
}

TEST(LabFigures, PhongBesideBlinnPhong)
{
  expectMatchesBaseline("phong-vs-blinn-phong",
    { floorUnderALowLight(lablight::ShadingModel::Phong, 0.0, 0.5),
      floorUnderALowLight(lablight::ShadingModel::BlinnPhong, 0.5, 1.0) });
}
