// attachLabShading (the actor's vtkShaderProperty, its mapper untouched) draws what
// applyLabShading (a vtkLabPolyDataMapper) draws: the same GLSL, the same lights.
#include "LabCheckerTexture.h"
#include "LabLights.h"
#include "LabShading.h"
#include "LabTestSupport.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkTexturedSphereSource.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
struct View
{
  vtkSmartPointer<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkActor> actor;
  vtkNew<vtkLight> extra; // a second point light, added later
};

// A textured sphere with a checker diffuse map, under 1 directional and 1 point light.
std::unique_ptr<View> view(lablight::ShadingModel model, bool attached)
{
  auto v = std::make_unique<View>();
  v->window = labtest::startWindow(200, 160);
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  v->actor->SetMapper(mapper);
  v->actor->GetProperty()->SetDiffuseColor(1, 0.8, 0.6);
  v->actor->GetProperty()->SetSpecular(1);
  v->actor->GetProperty()->SetSpecularPower(12);
  labtest::Checker checker;
  checker.even = { 255, 200, 60 };
  checker.odd = { 40, 90, 200 };
  v->actor->GetProperty()->SetTexture("diffuseTexture", labtest::makeCheckerTexture(checker));
  v->renderer->AddActor(v->actor);
  v->renderer->AddLight(lablight::makeDirectionalLight({ -0.3, -0.5, -1 }, { 0.8, 0.8, 0.9 }));
  v->renderer->AddLight(lablight::makePointLight({ 0.8, 0.6, 1.2 }, { 1, 0.35, 0.44 }, { 1, 0.6, 0.3 }));
  v->renderer->GetActiveCamera()->SetPosition(0, 0, 3);
  v->renderer->ResetCameraClippingRange();
  v->window->AddRenderer(v->renderer);
  if (attached)
  {
    EXPECT_TRUE(lablight::attachLabShading(v->actor, v->renderer, model));
  }
  else
  {
    EXPECT_TRUE(lablight::applyLabShading(v->actor, model));
  }
  return v;
}

void expectSame(View& mapper, View& attached, const char* when)
{
  const labtest::Image a = labtest::grab(mapper.window);
  const labtest::Image b = labtest::grab(attached.window);
  EXPECT_GT(labtest::luminanceDeviation(a), 10.0) << when;
  // One GLSL, one rasteriser: any difference would be a different light or map reaching it.
  EXPECT_LE(labtest::maxChannelDifference(a, b), 1) << when;
}
}

TEST(AttachedShading, DrawsWhatTheLabMapperDraws)
{
  for (auto model : { lablight::ShadingModel::BlinnPhong, lablight::ShadingModel::Phong })
  {
    auto mapper = view(model, false);
    auto attached = view(model, true);
    ASSERT_TRUE(mapper->window && attached->window);
    EXPECT_STREQ(attached->actor->GetMapper()->GetClassName(), "vtkOpenGLPolyDataMapper")
      << "the mapper stays as it was";
    expectSame(*mapper, *attached, lablight::shadingModelName(model));
  }
}

TEST(AttachedShading, TakesTheLookAsTheLabMapperDoes)
{
  // sRGB, and maps off: each changes the picture, and the attached shading follows the mapper.
  for (const lablight::LabLook look : { lablight::LabLook{ lablight::ShadingModel::BlinnPhong, true, lablight::ColorSpace::SRGB },
         lablight::LabLook{ lablight::ShadingModel::Phong, false, lablight::ColorSpace::Linear } })
  {
    auto mapper = view(lablight::ShadingModel::BlinnPhong, false);
    auto attached = view(lablight::ShadingModel::BlinnPhong, true);
    ASSERT_TRUE(mapper->window && attached->window);
    const labtest::Image before = labtest::grab(attached->window);
    EXPECT_TRUE(lablight::setLabLook(mapper->actor, look));
    EXPECT_TRUE(lablight::setLabLook(attached->actor, look));
    expectSame(*mapper, *attached, look.maps ? "srgb" : "no maps, phong");
    EXPECT_GT(labtest::maxChannelDifference(before, labtest::grab(attached->window)), 20) << "the look changed it";
  }
  vtkNew<vtkActor> bare;
  EXPECT_FALSE(lablight::setLabLook(bare, {})) << "no lab shading to set";
}

TEST(AttachedShading, FollowsTheLightsFromFrameToFrame)
{
  auto mapper = view(lablight::ShadingModel::BlinnPhong, false);
  auto attached = view(lablight::ShadingModel::BlinnPhong, true);
  ASSERT_TRUE(mapper->window && attached->window);
  const labtest::Image before = labtest::grab(attached->window);
  for (View* v : { mapper.get(), attached.get() })
  {
    v->extra->SetPositional(true);
    v->extra->SetConeAngle(180);
    v->extra->SetPosition(-1, -0.5, 1.5);
    v->extra->SetColor(0.2, 1, 0.3);
    v->extra->SetAttenuationValues(1, 0.09, 0.032);
    v->renderer->AddLight(v->extra);
  }
  expectSame(*mapper, *attached, "a point light added");
  EXPECT_GT(labtest::fractionDifferent(before, labtest::grab(attached->window), 4), 0.05);
  for (View* v : { mapper.get(), attached.get() })
  {
    v->renderer->GetActiveCamera()->Azimuth(35); // eye space moves: the lights move with it
  }
  expectSame(*mapper, *attached, "the camera turned");
}

TEST(AttachedShading, NoLightOnIsBlack)
{
  auto attached = view(lablight::ShadingModel::BlinnPhong, true);
  ASSERT_TRUE(attached->window);
  attached->renderer->AutomaticLightCreationOff(); // else VTK lights a headlight when none is on
  vtkLightCollection* lights = attached->renderer->GetLights();
  lights->InitTraversal();
  while (vtkLight* light = lights->GetNextItem())
  {
    light->SwitchOff();
  }
  const labtest::Image image = labtest::grab(attached->window);
  EXPECT_EQ(labtest::maxChannelDifference(
              image, labtest::Image{ image.width, image.height, std::vector<std::uint8_t>(image.rgb.size(), 0) }),
    0)
    << "ambient is per light: no light, no colour";
}

// An actor with lighting off was a shader compile error, then a crash: it is drawn as VTK
// draws it unlit (the lab mapper leaves it to VTK too), and lit again when lighting is back.
TEST(AttachedShading, LightingOffIsVTKsUnlitColour)
{
  auto mapper = view(lablight::ShadingModel::BlinnPhong, false);
  auto attached = view(lablight::ShadingModel::BlinnPhong, true);
  ASSERT_TRUE(mapper->window && attached->window);
  mapper->actor->GetProperty()->LightingOff();
  attached->actor->GetProperty()->LightingOff();
  const labtest::Image unlit = labtest::grab(attached->window);
  EXPECT_LE(labtest::maxChannelDifference(labtest::grab(mapper->window), unlit), 1);
  mapper->actor->GetProperty()->LightingOn();
  attached->actor->GetProperty()->LightingOn();
  expectSame(*mapper, *attached, "lighting on again");
  EXPECT_GT(labtest::maxChannelDifference(labtest::grab(attached->window), unlit), 10) << "the lights are back";
}

// 16 small bright lamps just above the sphere (radius 0.5), from the light grid's textures,
// each reaching some tiles only (its culling radius 0.43), through both paths.
TEST(AttachedShading, DrawsWhatTheLabMapperDrawsUnderManyCulledLights)
{
  auto mapper = view(lablight::ShadingModel::BlinnPhong, false);
  auto attached = view(lablight::ShadingModel::BlinnPhong, true);
  ASSERT_TRUE(mapper->window && attached->window);
  for (View* v : { mapper.get(), attached.get() })
  {
    v->renderer->GetActiveCamera()->Dolly(2.0); // the sphere fills the window
    v->renderer->ResetCameraClippingRange();
  }
  const labtest::Image before = labtest::grab(attached->window);
  for (View* v : { mapper.get(), attached.get() })
  {
    for (int i = 0; i < 16; ++i)
    {
      const double x = 0.3 * (i % 4 - 1.5) / 1.5;
      const double y = 0.3 * (i / 4 - 1.5) / 1.5;
      const double z = std::sqrt(0.505 * 0.505 - x * x - y * y); // on the side facing the camera
      v->renderer->AddLight(
        lablight::makePointLight({ x, y, z }, { 1, 0, 2e6 }, { 10, 20.0 + 10 * (i % 2), 30 }, 0, 0.5));
    }
  }
  expectSame(*mapper, *attached, "16 lamps");
  EXPECT_GT(labtest::fractionDifferent(before, labtest::grab(attached->window), 4), 0.005) << "the lamps show";
}
