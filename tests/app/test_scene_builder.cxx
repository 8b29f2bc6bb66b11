// Building a scene in VTK: scatter is deterministic, keeps its distance and shares one
// geometry; point lights get markers; lights come out as the lab's vtkLights; the default
// rig does not clip white.
#include "LabLightingReference.h"
#include "LabSceneBuilder.h"
#include "LabTestSupport.h"
#include "vtkLabInstancedMapper.h"
#include "vtkLabLight.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/string_cast.hpp>

#include <cmath>
#include <optional>
#include <set>
#include <tuple>

namespace
{
struct Built
{
  vtkSmartPointer<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  lablight::BuiltScene scene;
  std::vector<lablight::Vec3> positions; // of the copies, in order
  std::set<vtkMapper*> mappers;
};

std::unique_ptr<Built> build(const lablight::Scene& scene)
{
  auto built = std::make_unique<Built>();
  built->window = labtest::startWindow(64, 64);
  built->window->AddRenderer(built->renderer);
  built->scene = lablight::buildScene(scene, built->renderer, lablight::quietImport());
  vtkActorCollection* actors = built->renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  vtkNew<vtkMatrix4x4> m;
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    auto* copies = vtkLabInstancedMapper::SafeDownCast(actor->GetMapper());
    for (vtkIdType i = 0; copies && i < copies->GetNumberOfInstances(); ++i)
    {
      copies->GetInstance(i, m);
      built->positions.push_back({ m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3) });
      built->mappers.insert(copies);
    }
  }
  return built;
}

lablight::Scene scattered(unsigned seed, double minDistance)
{
  lablight::Scene scene;
  lablight::ScatterSpec spec;
  spec.model = labtest::sourcePath("data/models/crate.obj");
  spec.count = 60;
  spec.seed = seed;
  spec.min = { -10, 0, -10 };
  spec.max = { 10, 0, 10 };
  spec.minDistance = minDistance;
  scene.scatters.push_back(spec);
  scene.lights.emplace();
  lablight::LightParameters lamp;
  lamp.type = lablight::LightParameters::Type::Point;
  lamp.position = { 1, 2, 3 };
  lamp.range = 50;
  scene.lights->push_back(lamp);
  scene.lights->push_back(lablight::LightParameters{});
  return scene;
}
}

TEST(SceneBuilder, ScatterIsDeterministicKeepsItsDistanceAndSharesOneGeometry)
{
  const auto first = build(scattered(7, 1.5));
  const auto again = build(scattered(7, 1.5));
  const auto other = build(scattered(8, 1.5));
  ASSERT_EQ(first->positions.size(), 60u);
  EXPECT_EQ(first->positions, again->positions);
  EXPECT_NE(first->positions, other->positions);
  EXPECT_EQ(first->mappers.size(), 1u) << "all copies share one mapper and geometry";
  for (size_t i = 0; i < first->positions.size(); ++i)
  {
    const lablight::Vec3& p = first->positions[i];
    EXPECT_TRUE(p[0] >= -10 && p[0] <= 10 && p[1] == 0 && p[2] >= -10 && p[2] <= 10);
    for (size_t j = 0; j < i; ++j)
    {
      const lablight::Vec3& q = first->positions[j];
      EXPECT_GE(std::hypot(p[0] - q[0], p[2] - q[2]), 1.5) << i << " and " << j;
    }
  }
  const auto crowded = build(scattered(7, 0));
  double closest = 1e9;
  for (size_t i = 0; i < crowded->positions.size(); ++i)
  {
    for (size_t j = 0; j < i; ++j)
    {
      const auto& p = crowded->positions[i];
      const auto& q = crowded->positions[j];
      closest = std::min(closest, std::hypot(p[0] - q[0], p[2] - q[2]));
    }
  }
  EXPECT_LT(closest, 1.5) << "without min_distance, sixty copies in the box come closer";
}

TEST(SceneBuilder, LightsAndMarkers)
{
  const auto built = build(scattered(1, 0));
  ASSERT_EQ(built->scene.lights.size(), 2u);
  vtkLight* lamp = built->scene.lights[0];
  EXPECT_TRUE(lamp->GetPositional());
  EXPECT_GE(lamp->GetConeAngle(), 90);
  double k[3];
  lamp->GetAttenuationValues(k);
  EXPECT_DOUBLE_EQ(k[1], 0.09) << "range 50 is the Ogre row 1, 0.09, 0.032";
  EXPECT_DOUBLE_EQ(k[2], 0.032);
  EXPECT_DOUBLE_EQ(vtkLabLight::AmbientStrengthOf(lamp), 0.2);
  ASSERT_TRUE(built->scene.markers[0]);
  EXPECT_DOUBLE_EQ(built->scene.markers[0]->GetPosition()[2], 3);
  EXPECT_FALSE(built->scene.markers[1]) << "a directional light has no marker";
  EXPECT_FALSE(built->scene.lights[1]->GetPositional());
}

// The default rig's lights follow the camera, so their directions are in eye space already.
TEST(SceneBuilder, TheDefaultRigDoesNotWashOutAWhiteMatteSurface)
{
  labref::Lights lights;
  for (const lablight::LightParameters& light : lablight::defaultLightRig())
  {
    ASSERT_TRUE(light.followCamera);
    lights.directional.push_back(light);
  }
  ASSERT_EQ(lights.directional.size(), 2u);
  const labref::Material matte{ glm::dvec3(1.0), glm::dvec3(0.0), 32.0 };
  const auto facing = [](const lablight::Vec3& direction)
  { return glm::normalize(-glm::dvec3(direction[0], direction[1], direction[2])); };
  const glm::dvec3 p(0, 0, -5);
  const glm::dvec3 key =
    labref::shade(p, facing(lights.directional[0].direction), matte, lights, labref::Model::BlinnPhong);
  const glm::dvec3 fill =
    labref::shade(p, facing(lights.directional[1].direction), matte, lights, labref::Model::BlinnPhong);
  EXPECT_LE(key.r, 0.9) << "facing the key light, white must not clip (the old rig gave 1)";
  EXPECT_GE(key.r, 0.8) << "and still be bright";
  EXPECT_GE(key.r - fill.r, 0.1) << "the key light's side is visibly brighter than the fill's";
  EXPECT_NE(key.b, key.r) << "the fill is a little cooler than the key";
}

// No camera given: the view from the front and 25 degrees above, with the up axis up, fitted
// to the scene (the front is +z for +y, as VTK's; -y for +z, as F3D's --up), and back to it
// from anywhere, as the viewer's reset key places it.
TEST(SceneBuilder, TheDefaultCameraLooksFromTheFrontAndAboveWithTheUpAxisUp)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(1, 2, 3);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  const glm::dvec3 centre(1, 2, 3);
  ASSERT_EQ(lablight::defaultCameraElevation, 25.0);
  const double c = std::cos(glm::radians(25.0)), s = std::sin(glm::radians(25.0));
  // The up axis and the front, the side the camera is on before it rises.
  const std::vector<std::tuple<std::optional<lablight::Vec3>, glm::dvec3, glm::dvec3>> axes = {
    { std::nullopt, { 0, 1, 0 }, { 0, 0, 1 } },
    { lablight::Vec3{ 0, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
    { lablight::Vec3{ 0, -1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
    { lablight::Vec3{ 0, 0, 1 }, { 0, 0, 1 }, { 0, -1, 0 } },
    { lablight::Vec3{ 0, 0, -1 }, { 0, 0, -1 }, { 0, 1, 0 } },
    { lablight::Vec3{ 1, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 } },
    { lablight::Vec3{ -1, 0, 0 }, { -1, 0, 0 }, { 0, 0, 1 } },
  };
  std::vector<std::tuple<std::optional<lablight::Vec3>, glm::dvec3, glm::dvec3>> cases;
  for (const auto& [axis, a, front] : axes)
  {
    cases.emplace_back(axis, -(front * c + a * s), a * c - front * s); // looking down onto it, up tilted back
  }
  for (const auto& [axis, looking, up] : cases)
  {
    camera->Azimuth(70); // moved by hand
    camera->Elevation(20);
    camera->Roll(30);
    lablight::CameraSpec spec;
    spec.upAxis = axis;
    lablight::placeCamera(spec, renderer);
    const glm::dvec3 dop = glm::make_vec3(camera->GetDirectionOfProjection());
    const glm::dvec3 viewUp = glm::make_vec3(camera->GetViewUp());
    const glm::dvec3 focal = glm::make_vec3(camera->GetFocalPoint());
    const std::string name = axis ? glm::to_string(glm::make_vec3(axis->data())) : "none";
    EXPECT_LT(glm::distance(dop, looking), 1e-9) << name << ": looking along " << glm::to_string(dop);
    EXPECT_LT(glm::distance(viewUp, up), 1e-9) << name << ": up " << glm::to_string(viewUp);
    EXPECT_LT(glm::distance(focal, centre), 1e-9) << name;
  }
}
