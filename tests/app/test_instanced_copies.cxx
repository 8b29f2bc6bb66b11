// The copies of a scatter drawn as instances (vtkLabInstancedMapper): the same picture as one
// actor per copy within 1/255, with and without shadows, on every backend; one actor per
// part of the model, whatever the count; the copies' placements are the scatter's.
#include "LabSceneBuilder.h"
#include "LabTestSupport.h"
#include "vtkLabInstancedMapper.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace
{
// Fifty textured crates (diffuse and specular maps), each turned and scaled, and a leaning
// ellipsoid (a sphere stretched: its normals need the inverse transpose), on the tiled ground, in light that comes from
// the side so that a wrong yaw or normal shows, and with it the crates' shadows.
lablight::Scene crates(bool shadows)
{
  lablight::Scene scene;
  lablight::ObjectSpec ground;
  ground.model = labtest::sourcePath("data/models/ground.obj");
  scene.objects.push_back(ground);
  lablight::ObjectSpec leaning; // turned about every axis and scaled unevenly: an ellipsoid
  leaning.model = labtest::sourcePath("data/models/sphere.obj");
  leaning.position = { 0, 2.5, 2 };
  leaning.rotation = { 25, 40, 15 };
  leaning.scale = { 1.6, 0.5, 1 };
  scene.objects.push_back(leaning);
  lablight::ScatterSpec spec;
  spec.model = labtest::sourcePath("data/models/crate.obj");
  spec.count = 50;
  spec.seed = 5;
  spec.min = { -6, 0, -6 };
  spec.max = { 6, 1, 6 };
  spec.scale = 0.7;
  spec.minDistance = 1.2;
  scene.scatters.push_back(spec);
  scene.camera.position = lablight::Vec3{ 2, 9, 13 };
  scene.camera.focalPoint = lablight::Vec3{ 0, 0, 0 };
  scene.lights.emplace();
  lablight::LightParameters sun;
  sun.direction = { -0.8, -1, -0.3 };
  sun.shadows = shadows;
  scene.lights->push_back(sun);
  lablight::LightParameters lamp;
  lamp.type = lablight::LightParameters::Type::Point;
  lamp.position = { 2, 2, 3 };
  lamp.range = 20;
  scene.lights->push_back(lamp);
  return scene;
}

struct Rendered
{
  labtest::Image image;
  int actors = 0; // the light markers left out
};

Rendered render(const lablight::Scene& scene, lablight::Copies copies)
{
  vtkSmartPointer<vtkRenderWindow> window = labtest::startWindow(320, 180);
  if (!window)
  {
    return {};
  }
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  const lablight::BuiltScene built = lablight::buildScene(scene, renderer, lablight::quietImport(), {}, true, copies);
  Rendered rendered;
  rendered.image = labtest::grab(window);
  rendered.actors = renderer->GetActors()->GetNumberOfItems();
  for (vtkActor* marker : built.markers)
  {
    rendered.actors -= marker ? 1 : 0;
  }
  return rendered;
}

void expectTheSamePicture(bool shadows)
{
  const Rendered instanced = render(crates(shadows), lablight::Copies::Instanced);
  const Rendered actors = render(crates(shadows), lablight::Copies::Actors);
  EXPECT_EQ(instanced.actors, 3) << "the ground's, the sphere's and the crate's one part";
  EXPECT_EQ(actors.actors, 52);
  EXPECT_GT(labtest::luminanceDeviation(actors.image), 10) << "crates in the picture";
  // Within 1/255 but for a few silhouette pixels: a copy's vertices are placed in float on the
  // GPU, where VTK's per-actor matrix is composed in double, and llvmpipe snaps vertices to
  // 1/256 pixel, so an edge may cross a pixel's centre a snap earlier (5 to 9 pixels of 57,600
  // seen; a wrong yaw or normal changes thousands).
  EXPECT_LE(labtest::fractionDifferent(instanced.image, actors.image, 1), 0.0005);
  if (::testing::Test::HasFailure())
  {
    const std::string name = shadows ? "instanced-shadows" : "instanced";
    labtest::writePng(instanced.image, labtest::binaryPath("tests/out/" + name + ".png"));
    labtest::writePng(actors.image, labtest::binaryPath("tests/out/" + name + ".actors.png"));
  }
}

// A model of two parts (materials): two quads.
std::string twoPartModel()
{
  const std::filesystem::path folder = labtest::binaryPath("tests/out/two-parts");
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "two.mtl") << "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n";
  std::ofstream(folder / "two.obj") << "mtllib two.mtl\n"
                                       "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
                                       "usemtl red\nf 1 2 3 4\nusemtl blue\nf 2 5 6 3\n";
  return (folder / "two.obj").string();
}
}

TEST(InstancedCopies, DrawTheSamePictureAsOneActorPerCopy)
{
  expectTheSamePicture(false);
}

TEST(InstancedCopies, DrawTheSamePictureWithShadows)
{
  expectTheSamePicture(true);
}

TEST(InstancedCopies, AreOneActorPerPartOfTheModel)
{
  lablight::Scene scene;
  lablight::ScatterSpec spec;
  spec.model = twoPartModel();
  spec.count = 30;
  spec.max = { 10, 0, 10 };
  scene.scatters.push_back(spec);
  lablight::ObjectSpec object;
  object.model = spec.model;
  scene.objects.push_back(object);
  const Rendered actors = render(scene, lablight::Copies::Actors);
  const Rendered instanced = render(scene, lablight::Copies::Instanced);
  EXPECT_EQ(actors.actors, 2 * 31);
  EXPECT_EQ(instanced.actors, 2) << "each part one actor, with the object and the scatter's copies";
}

TEST(InstancedCopies, ArePlacedAsTheScatterPlacesEachCopy)
{
  // One window each: the importer puts its actors in its window's first renderer.
  vtkSmartPointer<vtkRenderWindow> first = labtest::startWindow(32, 32);
  vtkSmartPointer<vtkRenderWindow> second = labtest::startWindow(32, 32);
  ASSERT_TRUE(first && second);
  vtkNew<vtkRenderer> instanced;
  vtkNew<vtkRenderer> actors;
  first->AddRenderer(instanced);
  second->AddRenderer(actors);
  lablight::buildScene(crates(false), instanced, lablight::quietImport(), {}, true, lablight::Copies::Instanced);
  lablight::buildScene(crates(false), actors, lablight::quietImport(), {}, true, lablight::Copies::Actors);
  auto* mapper = vtkLabInstancedMapper::SafeDownCast(
    vtkActor::SafeDownCast(instanced->GetActors()->GetItemAsObject(2))->GetMapper());
  ASSERT_TRUE(mapper);
  ASSERT_EQ(mapper->GetNumberOfInstances(), 50);
  vtkNew<vtkMatrix4x4> placement;
  for (int i = 0; i < 50; ++i)
  {
    mapper->GetInstance(i, placement);
    vtkMatrix4x4* expected = vtkActor::SafeDownCast(actors->GetActors()->GetItemAsObject(2 + i))->GetUserMatrix();
    for (int k = 0; k < 16; ++k)
    {
      ASSERT_EQ(placement->GetData()[k], expected->GetData()[k]) << "copy " << i << ", element " << k;
    }
  }
  double a[6];
  double b[6];
  instanced->ComputeVisiblePropBounds(a);
  actors->ComputeVisiblePropBounds(b);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_NEAR(a[k], b[k], 1e-9) << "the instanced actor's bounds are every copy's";
  }
}
