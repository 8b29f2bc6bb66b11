// The conformance suite, part 1: VTK's rendering features drawn with VTK's shading and with
// the lab's (its mapper, and attached), on the backend under test. Each test asserts that
// the feature survives and, where the lab's model applies, that lit pixels match the CPU
// reference within 2/255 (tests/shading/test_lab_lighting.cxx says why 2).
#include "LabCheckerTexture.h"
#include "LabFeatureScene.h"
#include "LabLights.h"
#include "LabShading.h"
#include "vtkLabPolyDataMapper.h"
#include "vtkLabShading.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkLookupTable.h>
#include <vtkOutlineSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTexture.h>
#include <vtkTransform.h>
#include <vtkUnsignedCharArray.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

using labtest::Image;
using labtest::Shading;

namespace
{
constexpr double tolerance = 2.0;
constexpr int cx = labtest::featureWidth / 2, cy = labtest::featureHeight / 2;

const lablight::LightParameters frontLight = lablight::directionalLight({ -0.3, -0.4, -1 }, { 1, 0.9, 0.8 });

labref::Lights oneLight(const lablight::LightParameters& light)
{
  labref::Lights lights;
  lights.directional.push_back(light);
  return lights;
}

// Renders the scene `build` makes with `shading` (a failed window fails the test).
Image render(Shading shading, const std::function<void(vtkRenderer*)>& build)
{
  labtest::FeatureScene scene = labtest::featureScene(shading, build);
  return scene.window ? labtest::grab(scene.window) : Image{};
}

int countPixels(const Image& image, const std::function<bool(const std::uint8_t*)>& is)
{
  int n = 0;
  for (int y = 0; y < image.height; ++y)
  {
    for (int x = 0; x < image.width; ++x)
    {
      n += is(image.at(x, y)) ? 1 : 0;
    }
  }
  return n;
}

bool lit(const std::uint8_t* p)
{
  return p[0] + p[1] + p[2] > 12;
}

// The quad under frontLight: the lab's colour at pixel (x, y) for Kd, Ks 1 and Ns.
glm::dvec3 quadReference(int x, int y, const glm::dvec3& kd, double ns = 32, double parallelScale = 0)
{
  labref::Material material;
  material.base = kd;
  material.ns = ns;
  return labref::shade(
    labtest::eyePoint(x, y, parallelScale), { 0, 0, 1 }, material, oneLight(frontLight), labref::Model::BlinnPhong);
}

void addFrontLight(vtkRenderer* renderer)
{
  renderer->AddLight(lablight::makeLight(frontLight));
}
}

TEST(VtkFeatures, LitSurfaceMatchesTheReference)
{
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const glm::dvec3 kd(0.9, 0.5, 0.3);
    const Image image = render(shading,
      [&](vtkRenderer* r)
      {
        addFrontLight(r);
        r->AddActor(labtest::featureActor(labtest::featureQuad(), kd));
      });
    ASSERT_FALSE(image.rgb.empty());
    for (auto [x, y] : { std::pair{ cx, cy }, std::pair{ 45, 25 }, std::pair{ 115, 90 } })
    {
      EXPECT_LE(labtest::offBy(image, x, y, quadReference(x, y, kd)), tolerance)
        << labtest::shadingName(shading) << " at " << x << "," << y;
    }
  }
}

// VTK's edge code sets the diffuse colour to 0 and the ambient to the edge colour, which the
// lab ignored: edges came out black.
TEST(VtkFeatures, EdgesKeepTheirColour)
{
  const auto build = [](vtkRenderer* r)
  {
    addFrontLight(r);
    auto actor = labtest::featureActor(labtest::featureQuad(true, 4), { 0.3, 0.3, 0.9 });
    actor->GetProperty()->EdgeVisibilityOn();
    actor->GetProperty()->SetEdgeColor(1, 0, 0);
    actor->GetProperty()->SetLineWidth(3);
    r->AddActor(actor);
  };
  const auto red = [](const std::uint8_t* p) { return p[0] > 200 && p[1] < 50 && p[2] < 50; };
  const int vtkEdges = countPixels(render(Shading::VTK, build), red);
  ASSERT_GT(vtkEdges, 300);
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image image = render(shading, build);
    EXPECT_GT(countPixels(image, red), vtkEdges * 8 / 10) << labtest::shadingName(shading);
    const glm::dvec3 inside = quadReference(cx + 8, cy + 8, { 0.3, 0.3, 0.9 });
    EXPECT_LE(labtest::offBy(image, cx + 8, cy + 8, inside), tolerance) << "between the edges, the lab's colour";
  }
}

// On a grey background, so that the lines VTK draws black (facing away, no ambient) count.
TEST(VtkFeatures, WireframeCoversWhatVTKCovers)
{
  const auto build = [](vtkRenderer* r)
  {
    r->SetBackground(0.3, 0.3, 0.3);
    addFrontLight(r);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.2);
    sphere->Update();
    auto actor = labtest::featureActor(sphere->GetOutput(), { 0.8, 0.8, 0.8 });
    actor->GetProperty()->SetRepresentationToWireframe();
    r->AddActor(actor);
  };
  const auto drawn = [](const std::uint8_t* p)
  { return std::abs(p[0] - 77) + std::abs(p[1] - 77) + std::abs(p[2] - 77) > 6; };
  const int vtkCovered = countPixels(render(Shading::VTK, build), drawn);
  ASSERT_GT(vtkCovered, 500);
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const int covered = countPixels(render(shading, build), drawn);
    EXPECT_NEAR(covered, vtkCovered, vtkCovered * 0.1) << labtest::shadingName(shading);
  }
}

// A triangle mesh without normals drawn as points: VTK leaves it unlit; the lab shaded it
// with a NaN normal. Lines without normals likewise, and attaching to a surface with its
// outline appended (lines and triangles in one polydata) crashed on a shader compile error.
TEST(VtkFeatures, UnlitPointsAndLinesAreVTKs)
{
  const auto points = [](vtkRenderer* r)
  {
    addFrontLight(r);
    auto actor = labtest::featureActor(labtest::featureQuad(false, 8), { 0.2, 0.9, 0.4 });
    actor->GetProperty()->SetRepresentationToPoints();
    actor->GetProperty()->SetPointSize(4);
    r->AddActor(actor);
  };
  const auto surfaceAndOutline = [](vtkRenderer* r)
  {
    addFrontLight(r);
    vtkNew<vtkSphereSource> sphere;
    vtkNew<vtkOutlineSource> outline; // the sphere's bounding box
    outline->SetBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
    vtkNew<vtkAppendPolyData> both;
    both->AddInputConnection(sphere->GetOutputPort());
    both->AddInputConnection(outline->GetOutputPort());
    both->Update();
    both->GetOutput()->GetPointData()->SetNormals(nullptr);
    r->AddActor(labtest::featureActor(both->GetOutput(), { 0.9, 0.9, 0.2 }));
  };
  const Image vtkPoints = render(Shading::VTK, points);
  ASSERT_GT(countPixels(vtkPoints, lit), 200);
  const Image vtkBoth = render(Shading::VTK, surfaceAndOutline);
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    EXPECT_LE(labtest::maxChannelDifference(render(shading, points), vtkPoints), 1) << labtest::shadingName(shading);
    const Image both = render(shading, surfaceAndOutline);
    ASSERT_FALSE(both.rgb.empty());
    // Away from the sphere's disc (radius about 22 pixels), what is drawn is the outline:
    // VTK's unlit colour.
    int outlinePixels = 0;
    for (int y = 0; y < both.height; ++y)
    {
      for (int x = 0; x < both.width; ++x)
      {
        if (std::hypot(x - cx, y - cy) > 28 && lit(vtkBoth.at(x, y)))
        {
          ++outlinePixels;
          EXPECT_LE(labtest::offBy(both, x, y, labtest::pixel(vtkBoth, x, y) / 255.0), 1)
            << labtest::shadingName(shading) << " at " << x << "," << y;
        }
      }
    }
    EXPECT_GT(outlinePixels, 50);
    EXPECT_GT(labtest::luminanceDeviation(both), 10.0) << "the sphere is lit";
  }
}

TEST(VtkFeatures, TubesAreLitAcross)
{
  const auto build = [](vtkRenderer* r)
  {
    addFrontLight(r);
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(-1.5, 0, 0);
    points->InsertNextPoint(1.5, 0, 0);
    vtkNew<vtkCellArray> lines;
    const vtkIdType line[2] = { 0, 1 };
    lines->InsertNextCell(2, line);
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetLines(lines);
    auto actor = labtest::featureActor(data, { 0.9, 0.6, 0.2 });
    actor->GetProperty()->RenderLinesAsTubesOn();
    actor->GetProperty()->SetLineWidth(16);
    r->AddActor(actor);
  };
  for (Shading shading : { Shading::VTK, Shading::Lab })
  {
    const Image image = render(shading, build);
    ASSERT_FALSE(image.rgb.empty());
    const double middle = labtest::pixel(image, cx, cy).r;
    const double rim = labtest::pixel(image, cx, cy + 6).r;
    EXPECT_GT(middle, 40) << labtest::shadingName(shading);
    EXPECT_GT(std::abs(middle - rim), 8) << labtest::shadingName(shading) << ": the tube's normal turns across it";
  }
}

// Cell scalars through a lookup table: the mapped colour is the lab's Kd.
TEST(VtkFeatures, ScalarColoursAreTheBaseColour)
{
  for (bool cellScalars : { true, false })
  {
    const auto build = [cellScalars](vtkRenderer* r)
    {
      addFrontLight(r);
      auto quad = labtest::featureQuad(true, 2);
      vtkNew<vtkFloatArray> values;
      values->SetName("value");
      const vtkIdType n = cellScalars ? quad->GetNumberOfCells() : quad->GetNumberOfPoints();
      for (vtkIdType i = 0; i < n; ++i)
      {
        values->InsertNextValue(0.25); // one colour everywhere: the pixel's Kd is known
      }
      (cellScalars ? static_cast<vtkDataSetAttributes*>(quad->GetCellData()) : quad->GetPointData())
        ->SetScalars(values);
      auto actor = labtest::featureActor(quad);
      vtkNew<vtkLookupTable> table;
      table->SetHueRange(0.66, 0.0);
      table->SetRange(0, 1);
      table->Build();
      actor->GetMapper()->SetLookupTable(table);
      actor->GetMapper()->SetScalarRange(0, 1);
      actor->GetMapper()->ScalarVisibilityOn();
      r->AddActor(actor);
    };
    vtkNew<vtkLookupTable> table;
    table->SetHueRange(0.66, 0.0);
    table->SetRange(0, 1);
    table->Build();
    double rgb[3];
    table->GetColor(0.25, rgb);
    const glm::dvec3 kd = glm::round(glm::dvec3(rgb[0], rgb[1], rgb[2]) * 255.0) / 255.0; // VTK maps to bytes
    for (Shading shading : { Shading::Lab, Shading::Attached })
    {
      const Image image = render(shading, build);
      ASSERT_FALSE(image.rgb.empty());
      EXPECT_LE(labtest::offBy(image, 50, 70, quadReference(50, 70, kd)), tolerance)
        << labtest::shadingName(shading) << (cellScalars ? " cell" : " point") << " scalars";
    }
  }
}

// The feature quad with its texture coordinates times `scale`: a map transform baked in.
vtkSmartPointer<vtkPolyData> quadWithScaledTCoords(double scale)
{
  auto quad = labtest::featureQuad();
  vtkDataArray* tcoords = quad->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    tcoords->SetTuple2(i, tcoords->GetComponent(i, 0) * scale, tcoords->GetComponent(i, 1) * scale);
  }
  return quad;
}

// VTK 9.1 applies only the actor texture's transform, to every texture coordinate: the
// specular map's own was ignored and the diffuse map's applied to it too.
TEST(VtkFeatures, EachMapHasItsOwnTransform)
{
  const auto scaled = [](double s)
  {
    vtkNew<vtkTransform> t;
    t->Scale(s, s, 1);
    return vtkSmartPointer<vtkTransform>(t);
  };
  labtest::Checker checker;
  checker.even = { 255, 255, 255 };
  checker.odd = { 30, 30, 30 };
  labtest::Checker white;
  white.even = white.odd = { 255, 255, 255 };
  // The quad lit head-on from the camera with Ns 1, so that the specular map shows everywhere.
  const auto scene = [&](double diffuseScale, double specularScale, double bakedScale)
  {
    return [=](vtkRenderer* r)
    {
      r->AddLight(lablight::makeDirectionalLight({ 0, 0, -1 }));
      auto quad = quadWithScaledTCoords(bakedScale);
      auto actor = labtest::featureActor(quad, { 0.3, 0.3, 0.3 });
      actor->GetProperty()->SetSpecularPower(1);
      auto diffuse = labtest::makeCheckerTexture(white);
      diffuse->SetTransform(scaled(diffuseScale));
      diffuse->RepeatOn();
      actor->SetTexture(diffuse); // VTK applies its transform to every coordinate
      auto specular = labtest::makeCheckerTexture(checker);
      specular->SetTransform(scaled(specularScale));
      specular->RepeatOn();
      actor->GetProperty()->SetTexture("specularTexture", specular);
      r->AddActor(actor);
    };
  };
  // A property diffuse map with its own transform, no actor texture: as if baked in.
  const auto diffuseScene = [&](double mapScale, double bakedScale)
  {
    return [=](vtkRenderer* r)
    {
      r->AddLight(lablight::makeDirectionalLight({ 0, 0, -1 }));
      auto quad = quadWithScaledTCoords(bakedScale);
      auto actor = labtest::featureActor(quad, { 0.8, 0.8, 0.8 });
      auto diffuse = labtest::makeCheckerTexture(checker);
      diffuse->SetTransform(scaled(mapScale));
      diffuse->RepeatOn();
      actor->GetProperty()->SetTexture("diffuseTexture", diffuse);
      r->AddActor(actor);
    };
  };
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image baked = render(shading, diffuseScene(1, 3));
    EXPECT_GT(labtest::maxChannelDifference(baked, render(shading, diffuseScene(1, 1))), 20) << "a scale that shows";
    EXPECT_LE(labtest::maxChannelDifference(render(shading, diffuseScene(3, 1)), baked), 1)
      << labtest::shadingName(shading) << ": the diffuse map's own transform is not applied";
    const Image reference = render(shading, scene(1, 1, 1));
    ASSERT_GT(labtest::luminanceDeviation(reference), 10.0) << "the specular checker shows";
    EXPECT_LE(labtest::maxChannelDifference(render(shading, scene(3, 1, 1)), reference), 1)
      << labtest::shadingName(shading) << ": the diffuse map's transform reaches the specular map";
    EXPECT_LE(labtest::maxChannelDifference(render(shading, scene(1, 3, 1)), render(shading, scene(1, 1, 3))), 1)
      << labtest::shadingName(shading) << ": the specular map's own transform is not applied";
  }
}

// Two-sided lighting and a backface property: the back of the quad, facing the camera, is
// lit as a front face with the backface property's colour.
TEST(VtkFeatures, BackfacePropertyAndTwoSidedLighting)
{
  const glm::dvec3 back(0.2, 0.8, 0.3);
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image image = render(shading,
      [&](vtkRenderer* r)
      {
        addFrontLight(r);
        r->TwoSidedLightingOn();
        auto actor = labtest::featureActor(labtest::featureQuad(), { 0.9, 0.1, 0.1 });
        actor->RotateY(180); // its back faces the camera
        vtkNew<vtkProperty> backface;
        backface->SetDiffuseColor(back.x, back.y, back.z);
        backface->SetSpecular(1);
        backface->SetSpecularPower(32);
        actor->SetBackfaceProperty(backface);
        r->AddActor(actor);
      });
    ASSERT_FALSE(image.rgb.empty());
    EXPECT_LE(labtest::offBy(image, cx, cy, quadReference(cx, cy, back)), tolerance) << labtest::shadingName(shading);
  }
}

TEST(VtkFeatures, ActorTransformsMoveTheNormal)
{
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image image = render(shading,
      [&](vtkRenderer* r)
      {
        addFrontLight(r);
        auto actor = labtest::featureActor(labtest::featureQuad(), { 0.7, 0.7, 0.7 });
        actor->RotateY(40);
        r->AddActor(actor);
      });
    ASSERT_FALSE(image.rgb.empty());
    labref::Material material;
    material.base = glm::dvec3(0.7);
    const glm::dvec3 n(std::sin(glm::radians(40.0)), 0, std::cos(glm::radians(40.0)));
    // The centre pixel still looks at the origin, which the rotation keeps in place.
    const glm::dvec3 expected =
      labref::shade({ 0, 0, -5 }, n, material, oneLight(frontLight), labref::Model::BlinnPhong);
    EXPECT_LE(labtest::offBy(image, cx, cy, expected), tolerance) << labtest::shadingName(shading);
  }
}

// The automatic headlight, then its intensity and its switch between frames.
TEST(VtkFeatures, HeadlightIntensityAndSwitch)
{
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    labtest::FeatureScene scene = labtest::featureScene(shading,
      [](vtkRenderer* r)
      {
        r->AutomaticLightCreationOn();
        r->AddActor(labtest::featureActor(labtest::featureQuad(), { 0.8, 0.6, 0.4 }));
      });
    ASSERT_TRUE(scene.window);
    labref::Material material;
    material.base = { 0.8, 0.6, 0.4 };
    // A plain vtkLight: the lab's strengths; the headlight travels along the view direction.
    const auto expected = [&](double intensity)
    {
      return labref::shade({ 0, 0, -5 }, { 0, 0, 1 }, material,
        oneLight(lablight::directionalLight({ 0, 0, -1 }, { intensity, intensity, intensity })),
        labref::Model::BlinnPhong);
    };
    EXPECT_LE(labtest::offBy(labtest::grab(scene.window), cx, cy, expected(1)), tolerance)
      << labtest::shadingName(shading) << ": the first frame already has VTK's headlight";
    auto* headlight = static_cast<vtkLight*>(scene.renderer->GetLights()->GetItemAsObject(0));
    headlight->SetIntensity(0.5);
    EXPECT_LE(labtest::offBy(labtest::grab(scene.window), cx, cy, expected(0.5)), tolerance)
      << labtest::shadingName(shading);
    scene.renderer->AutomaticLightCreationOff(); // else VTK makes a new one when none is on
    headlight->SwitchOff();
    EXPECT_LE(labtest::offBy(labtest::grab(scene.window), cx, cy, glm::dvec3(0)), 0) << "no light on: black";
  }
}

// With a parallel camera V is (0, 0, 1) for every fragment.
TEST(VtkFeatures, ParallelProjectionViewsAlongTheAxis)
{
  const double scale = 1.0;
  const int x = 20, y = 15; // off the centre, where perspective's V differs
  const glm::dvec3 kd(0.5, 0.5, 0.5);
  labref::Material material;
  material.base = kd;
  material.ns = 8;
  // The reference's V is normalize(-P): at z = -5e6, far behind, that is (0, 0, 1).
  glm::dvec3 p = labtest::eyePoint(x, y, scale);
  const glm::dvec3 parallel =
    labref::shade({ p.x, p.y, -5e6 }, { 0, 0, 1 }, material, oneLight(frontLight), labref::Model::BlinnPhong);
  const glm::dvec3 perspective =
    labref::shade(p, { 0, 0, 1 }, material, oneLight(frontLight), labref::Model::BlinnPhong);
  ASSERT_GT(glm::length(parallel - perspective) * 255, 6.0) << "a pixel where the two differ";
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image image = render(shading,
      [&](vtkRenderer* r)
      {
        addFrontLight(r);
        r->GetActiveCamera()->ParallelProjectionOn();
        r->GetActiveCamera()->SetParallelScale(scale);
        auto actor = labtest::featureActor(labtest::featureQuad(), kd);
        actor->GetProperty()->SetSpecularPower(8);
        actor->SetScale(3); // the quad fills the view
        r->AddActor(actor);
      });
    ASSERT_FALSE(image.rgb.empty());
    EXPECT_LE(labtest::offBy(image, x, y, parallel), tolerance) << labtest::shadingName(shading);
  }
}

// vtkProperty::SetSpecularPower stops at 128; vtkLabShading::SetShininess reaches the shader.
TEST(VtkFeatures, ShininessAbove128)
{
  vtkNew<vtkProperty> property;
  vtkLabShading::SetShininess(property, 400);
  EXPECT_EQ(property->GetSpecularPower(), 128) << "plain VTK gets the nearest it can draw";
  EXPECT_EQ(vtkLabShading::GetShininess(property), 400);
  property->SetSpecularPower(50);
  EXPECT_EQ(vtkLabShading::GetShininess(property), 50) << "SpecularPower below 128 is used as given";

  // A highlight off the centre, where n = 400 and n = 128 differ.
  const int x = 70, y = 50;
  labref::Material material;
  const lablight::LightParameters light = lablight::directionalLight({ 0.1, 0.05, -1 });
  material.base = glm::dvec3(0.2);
  const auto expected = [&](double ns)
  {
    material.ns = ns;
    return labref::shade(labtest::eyePoint(x, y), { 0, 0, 1 }, material, oneLight(light), labref::Model::BlinnPhong);
  };
  ASSERT_GT(glm::length(expected(400) - expected(128)) * 255, 6.0);
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image image = render(shading,
      [&](vtkRenderer* r)
      {
        r->AddLight(lablight::makeLight(light));
        auto actor = labtest::featureActor(labtest::featureQuad(), glm::dvec3(0.2));
        vtkLabShading::SetShininess(actor->GetProperty(), 400);
        r->AddActor(actor);
      });
    ASSERT_FALSE(image.rgb.empty());
    EXPECT_LE(labtest::offBy(image, x, y, expected(400)), tolerance) << labtest::shadingName(shading);
  }
}

// Switching the model or the maps rebuilds the shaders only: the mapper is not modified,
// so VTK keeps its vertex buffers.
TEST(VtkFeatures, ModelSwitchKeepsTheVertexBuffers)
{
  labtest::FeatureScene scene = labtest::featureScene(Shading::Lab,
    [](vtkRenderer* r)
    {
      addFrontLight(r);
      r->AddActor(labtest::featureActor(labtest::featureQuad(), { 0.5, 0.5, 0.5 }));
    });
  ASSERT_TRUE(scene.window);
  const Image blinn = labtest::grab(scene.window);
  auto* mapper = vtkLabPolyDataMapper::SafeDownCast(
    static_cast<vtkActor*>(scene.renderer->GetActors()->GetItemAsObject(0))->GetMapper());
  ASSERT_TRUE(mapper);
  const vtkMTimeType before = mapper->GetMTime();
  mapper->SetShadingModel(lablight::ShadingModel::Phong);
  mapper->SetUseMaps(false);
  EXPECT_EQ(mapper->GetMTime(), before);
  EXPECT_GT(labtest::maxChannelDifference(labtest::grab(scene.window), blinn), 3) << "Phong's highlight shows";
}
