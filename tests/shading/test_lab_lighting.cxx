// The lab's lighting on the GPU against its CPU reference (LabLightingReference.h): a
// known quad and a known sphere under known lights, each sampled pixel reconstructed by
// casting its ray through the camera.
#include "LabCheckerTexture.h"
#include "LabLightingReference.h"
#include "LabLights.h"
#include "LabTestSupport.h"
#include "vtkLabLight.h"
#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkInformation.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTexture.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <sstream>

namespace
{
constexpr int size = 200;
constexpr double viewAngle = 30.0; // degrees, vertical
// 8-bit output rounds to 1/510 at worst, and float arithmetic on the GPU adds well under
// 1/255; 2/255 leaves room for both, while a wrong term (ambient not attenuated, Phong for
// Blinn, a map missed) moves the sampled pixels by far more.
constexpr double tolerance = 2.0;

enum class Geometry
{
  Quad,   // z = 0, x and y in [-1, 1], texture coordinates (x + 1) / 2, (y + 1) / 2
  Sphere, // centre 0, radius 1
};

struct Scene
{
  Geometry geometry = Geometry::Quad;
  bool normals = true;
  glm::dvec3 kd{ 1.0 };
  glm::dvec3 ks{ 1.0 };
  double ns = 32.0;
  std::vector<lablight::LightParameters> directional; // world space
  std::vector<lablight::LightParameters> point;
  bool headlight = false;
  int switchedOff = 0; // extra point lights, switched off
  bool plainPointLights = false; // as plain vtkLights, their strengths in their information (ParaView's)
  lablight::ShadingModel model = lablight::ShadingModel::BlinnPhong;
  std::optional<labtest::Checker> diffuseMap;
  std::optional<labtest::Checker> specularMap;
  glm::dvec3 eye{ 0.0, 0.0, 5.0 };
};

glm::dvec3 glmOf(const lablight::Vec3& v)
{
  return { v[0], v[1], v[2] };
}

lablight::Vec3 vec(const glm::dvec4& v)
{
  return { v.x, v.y, v.z };
}

vtkSmartPointer<vtkPolyData> geometryOf(const Scene& scene)
{
  vtkSmartPointer<vtkPolyData> poly;
  if (scene.geometry == Geometry::Quad)
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-1, -1, 0);
    plane->SetPoint1(1, -1, 0);
    plane->SetPoint2(-1, 1, 0);
    plane->Update();
    poly = plane->GetOutput();
  }
  else
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(256);
    sphere->SetPhiResolution(128);
    sphere->Update();
    poly = sphere->GetOutput();
  }
  if (!scene.normals)
  {
    poly->GetPointData()->SetNormals(nullptr);
  }
  return poly;
}

labtest::Image render(const Scene& scene)
{
  auto window = labtest::startWindow(size, size);
  if (!window)
  {
    return {};
  }
  vtkNew<vtkLabPolyDataMapper> mapper;
  mapper->SetInputData(geometryOf(scene));
  mapper->SetShadingModel(scene.model);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetDiffuseColor(scene.kd.x, scene.kd.y, scene.kd.z);
  property->SetDiffuse(1.0);
  property->SetSpecularColor(scene.ks.x, scene.ks.y, scene.ks.z);
  property->SetSpecular(1.0);
  property->SetSpecularPower(scene.ns);
  if (scene.diffuseMap)
  {
    property->SetTexture("diffuseTexture", labtest::makeCheckerTexture(*scene.diffuseMap));
  }
  if (scene.specularMap)
  {
    property->SetTexture("specularTexture", labtest::makeCheckerTexture(*scene.specularMap));
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->AddActor(actor);
  if (scene.headlight)
  {
    renderer->AddLight(lablight::makeHeadlight());
  }
  for (const lablight::LightParameters& light : scene.directional)
  {
    renderer->AddLight(lablight::makeDirectionalLight(light.direction, light.colour, light.ambient, light.specular));
  }
  for (const lablight::LightParameters& light : scene.point)
  {
    vtkSmartPointer<vtkLight> lamp =
      lablight::makePointLight(light.position, light.attenuation, light.colour, light.ambient, light.specular);
    if (scene.plainPointLights)
    {
      vtkNew<vtkLight> plain;
      plain->DeepCopy(lamp);
      plain->GetInformation()->Set(vtkLabLight::AMBIENT_STRENGTH(), light.ambient);
      plain->GetInformation()->Set(vtkLabLight::SPECULAR_STRENGTH(), light.specular);
      lamp = plain;
    }
    renderer->AddLight(lamp);
  }
  for (int i = 0; i < scene.switchedOff; ++i)
  {
    auto off = lablight::makePointLight({ 0, 0, 0.5 }, {}, { 1, 1, 1 });
    off->SwitchOff();
    renderer->AddLight(off);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(scene.eye.x, scene.eye.y, scene.eye.z);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(viewAngle);
  camera->SetClippingRange(0.5, 20.0);
  window->AddRenderer(renderer);
  return labtest::grab(window);
}

// The contract's lights in eye space, from the world-space scene and glm's own view matrix.
labref::Lights eyeLights(const Scene& scene, const glm::dmat4& view)
{
  labref::Lights lights;
  if (scene.headlight)
  {
    lights.directional.push_back(lablight::directionalLight({ 0, 0, -1 }));
  }
  for (lablight::LightParameters light : scene.directional)
  {
    light.direction = vec(view * glm::dvec4(glmOf(light.direction), 0.0));
    lights.directional.push_back(light);
  }
  for (lablight::LightParameters light : scene.point)
  {
    if (int(lights.point.size()) == lablight::maxPointLights)
    {
      break; // the shader's limit: the first ones are used
    }
    light.position = vec(view * glm::dvec4(glmOf(light.position), 1.0));
    lights.point.push_back(light);
  }
  return lights;
}

struct Hit
{
  glm::dvec3 p;  // eye space
  glm::dvec3 n;  // eye space, unit
  glm::dvec2 uv; // texture coordinates (quad only)
};

// Where the ray through pixel (x, y) (row 0 at the top) meets the geometry's interior.
std::optional<Hit> castRay(const Scene& scene, const glm::dmat4& view, int x, int y)
{
  const double t = std::tan(glm::radians(viewAngle) / 2.0);
  const glm::dvec3 ray((2.0 * (x + 0.5) / size - 1.0) * t, (1.0 - 2.0 * (y + 0.5) / size) * t, -1.0);
  if (scene.geometry == Geometry::Quad)
  {
    const glm::dvec3 origin(view * glm::dvec4(0, 0, 0, 1));
    const glm::dvec3 normal = glm::normalize(glm::dvec3(view * glm::dvec4(0, 0, 1, 0)));
    const double along = glm::dot(origin, normal) / glm::dot(ray, normal);
    const glm::dvec3 p = along * ray;
    const glm::dvec3 world(glm::inverse(view) * glm::dvec4(p, 1.0));
    if (std::abs(world.x) > 0.95 || std::abs(world.y) > 0.95)
    {
      return std::nullopt;
    }
    return Hit{ p, glm::dot(normal, p) > 0 ? -normal : normal, (glm::dvec2(world) + 1.0) / 2.0 };
  }
  const glm::dvec3 centre(view * glm::dvec4(0, 0, 0, 1));
  const double a = glm::dot(ray, ray);
  const double b = -2.0 * glm::dot(ray, centre);
  const double c = glm::dot(centre, centre) - 1.0;
  const double disc = b * b - 4 * a * c;
  if (disc <= 0)
  {
    return std::nullopt;
  }
  const glm::dvec3 p = (-b - std::sqrt(disc)) / (2 * a) * ray;
  const glm::dvec3 n = glm::normalize(p - centre);
  if (glm::dot(n, glm::normalize(-p)) < 0.3) // near the silhouette the facets show
  {
    return std::nullopt;
  }
  return Hit{ p, n, glm::dvec2(0.0) };
}

// Renders the scene and compares >= 200 sampled interior pixels with the reference.
void expectMatchesReference(const Scene& scene)
{
  const labtest::Image image = render(scene);
  ASSERT_EQ(image.width, size);
  const glm::dmat4 view = glm::lookAt(scene.eye, glm::dvec3(0.0), glm::dvec3(0, 1, 0));
  const labref::Lights lights = eyeLights(scene, view);
  const labref::Model model =
    scene.model == lablight::ShadingModel::Phong ? labref::Model::Phong : labref::Model::BlinnPhong;
  const bool haveTCoords = scene.geometry == Geometry::Quad;
  int sampled = 0;
  int wrong = 0;
  double worst = 0;
  std::ostringstream firstWrong;
  for (int y = 2; y < size; y += 6)
  {
    for (int x = 2; x < size; x += 6)
    {
      const std::optional<Hit> hit = castRay(scene, view, x, y);
      if (!hit)
      {
        continue;
      }
      labref::Material material{ scene.kd, scene.ks, scene.ns };
      if (haveTCoords && scene.diffuseMap)
      {
        if (scene.diffuseMap->nearBorder(hit->uv, 0.1))
        {
          continue;
        }
        material.base *= scene.diffuseMap->texel(hit->uv);
      }
      if (haveTCoords && scene.specularMap)
      {
        if (scene.specularMap->nearBorder(hit->uv, 0.1))
        {
          continue;
        }
        material.spec *= scene.specularMap->texel(hit->uv);
      }
      const glm::dvec3 expected = 255.0 * labref::shade(hit->p, hit->n, material, lights, model);
      const std::uint8_t* got = image.at(x, y);
      ++sampled;
      double error = 0;
      for (int c = 0; c < 3; ++c)
      {
        error = std::max(error, std::abs(got[c] - expected[c]));
      }
      worst = std::max(worst, error);
      if (error > tolerance && wrong++ == 0)
      {
        firstWrong << "pixel (" << x << ", " << y << "): got " << int(got[0]) << " " << int(got[1]) << " "
                   << int(got[2]) << ", expected " << expected[0] << " " << expected[1] << " " << expected[2];
      }
    }
  }
  EXPECT_GE(sampled, 200) << "too few interior pixels sampled";
  EXPECT_EQ(wrong, 0) << wrong << " of " << sampled << " pixels differ by more than " << tolerance << "/255 (worst "
                      << worst << "); first " << firstWrong.str();
}

lablight::Attenuation row(double range)
{
  return lablight::attenuationForRange(range).preset.attenuation;
}

}

// (a) one directional light
TEST(LabLighting, DirectionalLightOnAQuad)
{
  Scene scene;
  scene.kd = { 1.0, 0.5, 0.2 };
  scene.directional.push_back(lablight::directionalLight({ -0.3, -0.4, -1.0 }));
  expectMatchesReference(scene);
}

TEST(LabLighting, DirectionalLightOnAQuadWithoutNormals)
{
  Scene scene;
  scene.normals = false;
  scene.kd = { 0.3, 0.9, 0.4 };
  scene.directional.push_back(lablight::directionalLight({ 0.5, 0.2, -1.0 }, { 1.0, 0.9, 0.8 }, 0.1, 0.8));
  expectMatchesReference(scene);
}

TEST(LabLighting, DirectionalLightOnASphere)
{
  Scene scene;
  scene.geometry = Geometry::Sphere;
  scene.kd = { 0.9, 0.45, 0.1 };
  scene.ns = 16;
  scene.directional.push_back(lablight::directionalLight({ -1.0, -1.0, -1.0 }));
  expectMatchesReference(scene);
}

TEST(LabLighting, HeadlightFollowsACameraOffTheAxis)
{
  Scene scene;
  scene.geometry = Geometry::Sphere;
  scene.eye = { 3.0, 2.0, 3.5 };
  scene.headlight = true;
  scene.point.push_back(lablight::pointLight({ 2.0, 0.0, 1.0 }, row(13), { 0.4, 0.6, 1.0 }));
  expectMatchesReference(scene);
}

// (b) one point light at several distances, for three of the Ogre3D rows
class PointLightFalloff : public ::testing::TestWithParam<std::tuple<double, double>>
{
};

TEST_P(PointLightFalloff, OnAQuadAndASphere)
{
  const auto [range, distance] = GetParam();
  for (Geometry geometry : { Geometry::Quad, Geometry::Sphere })
  {
    Scene scene;
    scene.geometry = geometry;
    scene.kd = { 1.0, 0.6, 0.3 };
    const double height = geometry == Geometry::Quad ? distance : 1.0 + distance;
    scene.point.push_back(lablight::pointLight({ 0.3, 0.2, height }, row(range)));
    expectMatchesReference(scene);
  }
}

INSTANTIATE_TEST_SUITE_P(OgreRows, PointLightFalloff,
  ::testing::Combine(::testing::Values(7.0, 20.0, 50.0), ::testing::Values(0.5, 1.5, 3.0)));

TEST(LabLighting, PointLightWithTheLabsOwnCoefficients)
{
  Scene scene;
  scene.point.push_back(lablight::pointLight({ -0.5, 0.5, 1.0 }, lablight::labExampleAttenuation));
  expectMatchesReference(scene);
}

// (c) a directional light and two point lights, and a switched-off one that must not count
TEST(LabLighting, DirectionalAndTwoPointLights)
{
  for (Geometry geometry : { Geometry::Quad, Geometry::Sphere })
  {
    Scene scene;
    scene.geometry = geometry;
    scene.kd = { 0.8, 0.8, 0.8 };
    scene.ns = 64;
    scene.directional.push_back(lablight::directionalLight({ 0.0, -1.0, -0.5 }, { 0.3, 0.3, 0.35 }, 0.1, 0.3));
    scene.point.push_back(lablight::pointLight({ -1.0, 0.0, 1.5 }, row(13), { 1.0, 0.3, 0.2 }));
    scene.point.push_back(lablight::pointLight({ 1.0, 0.5, 1.5 }, row(20), { 0.2, 0.5, 1.0 }, 0.05, 1.0));
    scene.switchedOff = 1;
    expectMatchesReference(scene);
  }
}

// A vtkLight that is no vtkLabLight keeps its own strengths in its information, each light
// its own, none divided among the others (ParaView's lights, through the LabLight plugin).
TEST(LabLighting, PlainPointLightsWithTheirStrengthsInTheirInformation)
{
  Scene scene;
  scene.kd = { 0.7, 0.6, 0.5 };
  scene.plainPointLights = true;
  scene.point.push_back(lablight::pointLight({ -0.6, 0.2, 1.0 }, row(13), { 1.0, 0.8, 0.6 }, 0.35, 0.9));
  scene.point.push_back(lablight::pointLight({ 0.7, -0.3, 1.2 }, row(20), { 0.4, 0.6, 1.0 }, 0.05, 0.2));
  expectMatchesReference(scene);
}

TEST(LabLighting, SixteenPointLightsAndADirectionalOne)
{
  Scene scene;
  scene.directional.push_back(lablight::directionalLight({ 0.2, 0.1, -1.0 }, { 0.2, 0.2, 0.2 }));
  for (int i = 0; i < 16; ++i)
  {
    const double angle = i * 2 * M_PI / 16;
    scene.point.push_back(lablight::pointLight({ 1.2 * std::cos(angle), 1.2 * std::sin(angle), 0.8 }, row(7),
      { 0.1 + 0.05 * (i % 4), 0.1, 0.3 - 0.015 * i }, 0.05, 0.2));
  }
  expectMatchesReference(scene);
}

TEST(LabLighting, MoreLightsThanSupportedUsesTheFirstOnes)
{
  Scene scene;
  for (int i = 0; i < lablight::maxPointLights + 8; ++i)
  {
    const double angle = i * 2 * M_PI / 40;
    scene.point.push_back(
      lablight::pointLight({ std::cos(angle), std::sin(angle), 1.0 }, row(20), { 0.06, 0.05, 0.04 }));
  }
  expectMatchesReference(scene);
}

// 256 small lamps over the quad, culled per tile: what the culling leaves out adds up to
// under 0.5/255, well inside the tolerance.
TEST(LabLighting, TwoHundredFiftySixPointLightsOnAQuad)
{
  Scene scene;
  scene.kd = { 0.9, 0.8, 0.7 };
  for (int i = 0; i < 256; ++i)
  {
    const double x = -0.95 + 1.9 * (i % 16) / 15.0;
    const double y = -0.95 + 1.9 * (i / 16) / 15.0;
    scene.point.push_back(lablight::pointLight(
      { x, y, 0.15 }, { 1, 0, 150 }, { 0.05 + 0.1 * (i % 3), 0.08, 0.15 - 0.04 * (i % 4) }, 0.02, 0.3));
  }
  expectMatchesReference(scene);
}

// (d) diffuse and specular checker maps
TEST(LabLighting, DiffuseAndSpecularCheckerMaps)
{
  const labtest::Checker diffuse{ 8, { 255, 140, 20 }, { 40, 90, 230 } };
  const labtest::Checker specular{ 4, { 255, 255, 255 }, { 20, 20, 20 } };
  for (int maps = 1; maps <= 3; ++maps)
  {
    Scene scene;
    scene.ns = 8;
    scene.point.push_back(lablight::pointLight({ 0.2, -0.2, 1.2 }, row(20)));
    scene.directional.push_back(lablight::directionalLight({ 0.0, 0.3, -1.0 }, { 0.5, 0.5, 0.5 }));
    if (maps & 1)
    {
      scene.diffuseMap = diffuse;
    }
    if (maps & 2)
    {
      scene.specularMap = specular;
    }
    expectMatchesReference(scene);
  }
}

TEST(LabLighting, MapsOnGeometryWithoutTextureCoordinatesAreIgnored)
{
  Scene scene;
  scene.geometry = Geometry::Sphere;
  scene.diffuseMap = labtest::Checker{ 8, { 255, 0, 0 }, { 0, 0, 255 } };
  scene.directional.push_back(lablight::directionalLight({ -0.2, -0.2, -1.0 }));
  expectMatchesReference(scene); // the reference skips maps where there are no coordinates
}

// (e) Phong against Blinn-Phong at low shininess, where Phong's cosine goes negative
TEST(LabLighting, PhongAndBlinnPhongDifferAtLowShininess)
{
  Scene scene;
  scene.ns = 2;
  scene.kd = { 0.3, 0.3, 0.3 };
  scene.point.push_back(lablight::pointLight({ -1.6, 0.0, 0.4 }, row(50)));
  for (auto model : { lablight::ShadingModel::Phong, lablight::ShadingModel::BlinnPhong })
  {
    scene.model = model;
    expectMatchesReference(scene);
  }
  scene.model = lablight::ShadingModel::Phong;
  const labtest::Image phong = render(scene);
  scene.model = lablight::ShadingModel::BlinnPhong;
  const labtest::Image blinn = render(scene);
  EXPECT_GT(labtest::maxChannelDifference(phong, blinn), 20) << "the two models look the same";
}
