// The conformance suite, part 2: VTK's render passes, selection and picking, light kits,
// composite data, glyphs and translucency under the lab's shading, against VTK's own.
#include "LabCheckerTexture.h"
#include "LabFeatureScene.h"
#include "LabLights.h"
#include "LabShading.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCameraPass.h>
#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkCompositePolyDataMapper2.h>
#include <vtkCubeSource.h>
#include <vtkGlyph3DMapper.h>
#include <vtkHardwareSelector.h>
#include <vtkIdTypeArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkLightKit.h>
#include <vtkLightingMapPass.h>
#include <vtkMatrix4x4.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkOpaquePass.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderPassCollection.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSSAOPass.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkSequencePass.h>
#include <vtkShadowMapBakerPass.h>
#include <vtkShadowMapPass.h>
#include <vtkTexture.h>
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

Image render(Shading shading, const std::function<void(vtkRenderer*)>& build)
{
  labtest::FeatureScene scene = labtest::featureScene(shading, build);
  return scene.window ? labtest::grab(scene.window) : Image{};
}

labref::Lights oneLight(const lablight::LightParameters& light)
{
  labref::Lights lights;
  lights.directional.push_back(light);
  return lights;
}

glm::dvec3 facingReference(
  const glm::dvec3& kd, const lablight::LightParameters& light, const glm::dvec3& p = { 0, 0, -5 })
{
  labref::Material material;
  material.base = kd;
  return labref::shade(p, { 0, 0, 1 }, material, oneLight(light), labref::Model::BlinnPhong);
}

// A box standing on a floor, seen from above and in front.
void boxOnFloor(vtkRenderer* r)
{
  vtkNew<vtkCubeSource> floor;
  floor->SetBounds(-3, 3, -0.1, 0, -3, 3);
  vtkNew<vtkCubeSource> box;
  box->SetBounds(-0.5, 0.5, 0, 1, -0.5, 0.5);
  for (vtkCubeSource* source : { floor.Get(), box.Get() })
  {
    source->Update();
    r->AddActor(labtest::featureActor(source->GetOutput(), { 0.8, 0.8, 0.8 }));
  }
  r->GetActiveCamera()->SetPosition(0, 4, 5);
  r->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  r->GetActiveCamera()->SetViewUp(0, 1, 0);
}

// SSAO changed 19,278 pixels of a scene under VTK's shading and 316 under the lab's: it
// hooks VTK's lighting tags, which the lab's code replaced.
int occludedPixels(Shading shading)
{
  const auto scene = [](bool ssao)
  {
    return [ssao](vtkRenderer* r)
    {
      boxOnFloor(r);
      r->AddLight(lablight::makeDirectionalLight({ -0.3, -1, -0.4 }));
      if (ssao)
      {
        vtkNew<vtkRenderStepsPass> basic;
        vtkNew<vtkSSAOPass> pass;
        pass->SetRadius(0.5);
        pass->SetKernelSize(64);
        pass->SetDelegatePass(basic);
        r->SetPass(pass);
      }
    };
  };
  const Image plain = render(shading, scene(false));
  const Image occluded = render(shading, scene(true));
  return int(labtest::fractionDifferent(plain, occluded, 4) * plain.width * plain.height);
}

// An actor drawing `blocks` with VTK's composite mapper (block colours possible), Ks 1, Ns 32.
vtkSmartPointer<vtkActor> compositeActor(vtkMultiBlockDataSet* blocks)
{
  vtkNew<vtkCompositePolyDataMapper2> mapper;
  mapper->SetInputDataObject(blocks);
  vtkNew<vtkCompositeDataDisplayAttributes> attributes;
  mapper->SetCompositeDataDisplayAttributes(attributes);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(1);
  actor->GetProperty()->SetSpecularPower(32);
  return actor;
}

void shadowPasses(vtkRenderer* r)
{
  vtkNew<vtkShadowMapPass> shadows;
  vtkNew<vtkSequencePass> sequence;
  vtkNew<vtkRenderPassCollection> passes;
  passes->AddItem(shadows->GetShadowMapBakerPass());
  passes->AddItem(shadows);
  sequence->SetPasses(passes);
  vtkNew<vtkCameraPass> camera;
  camera->SetDelegatePass(sequence);
  r->SetPass(camera);
}
}

TEST(VtkPasses, SSAODarkensTheLabsColourToo)
{
  const int vtk = occludedPixels(Shading::VTK);
  ASSERT_GT(vtk, 1000) << "SSAO shows in VTK's shading";
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    EXPECT_GT(occludedPixels(shading), vtk / 2) << labtest::shadingName(shading);
  }
}

// A shadow map's factor scales the lab's diffuse and specular terms: a fragment hidden from
// the light keeps only that light's ambient term (lab8-lighting.md, Shadows).
TEST(VtkPasses, ShadowMapsLeaveTheAmbientTerm)
{
  const auto build = [](bool shadows)
  {
    return [shadows](vtkRenderer* r)
    {
      boxOnFloor(r);
      lablight::LightParameters light = lablight::directionalLight({ 0.8, -1, 0 }); // the shadow falls to +x
      light.shadows = true;
      r->AddLight(lablight::makeLight(light));
      if (shadows)
      {
        shadowPasses(r);
      }
    };
  };
  for (Shading shading : { Shading::VTK, Shading::Lab, Shading::Attached })
  {
    const Image lit = render(shading, build(false));
    const Image shadowed = render(shading, build(true));
    ASSERT_FALSE(lit.rgb.empty());
    int darker = 0, ambientOnly = 0;
    const double ambient = 255 * lablight::defaultAmbientStrength * 0.8; // a x Kd of the floor
    for (int y = 0; y < lit.height; ++y)
    {
      for (int x = 0; x < lit.width; ++x)
      {
        const double g = labtest::pixel(shadowed, x, y).g;
        darker += g < labtest::pixel(lit, x, y).g - 20 ? 1 : 0;
        ambientOnly += g < labtest::pixel(lit, x, y).g - 20 && std::abs(g - ambient) <= tolerance ? 1 : 0;
      }
    }
    EXPECT_GT(darker, 300) << labtest::shadingName(shading) << ": the box's shadow falls on the floor";
    if (shading != Shading::VTK)
    {
      EXPECT_GT(ambientOnly, 100) << labtest::shadingName(shading) << ": well inside, only the ambient term";
    }
  }
  // A light with shadows off (ShadowAttenuation 0) casts none, with the pass in place.
  const Image withPass = render(Shading::Lab,
    [](vtkRenderer* r)
    {
      boxOnFloor(r);
      r->AddLight(lablight::makeDirectionalLight({ 0.8, -1, 0 }));
      shadowPasses(r);
    });
  const Image withoutPass = render(Shading::Lab,
    [](vtkRenderer* r)
    {
      boxOnFloor(r);
      r->AddLight(lablight::makeDirectionalLight({ 0.8, -1, 0 }));
    });
  EXPECT_LE(labtest::maxChannelDifference(withPass, withoutPass), 1);
}

// vtkLightingMapPass: its normals are VTK's exactly; its luminance is VTK's encoding of the
// lab's terms for a white material: (luminance of the ambient sum, diffuse, specular).
TEST(VtkPasses, LightingMapPass)
{
  const lablight::LightParameters light = lablight::directionalLight({ -0.3, -0.4, -1 }, { 0.7, 0.7, 0.7 });
  const auto build = [&light](vtkLightingMapPass::RenderMode type)
  {
    return [&light, type](vtkRenderer* r)
    {
      r->AddLight(lablight::makeLight(light));
      auto actor = labtest::featureActor(labtest::featureQuad(), { 0.3, 0.6, 0.9 });
      actor->RotateY(30);
      r->AddActor(actor);
      vtkNew<vtkLightingMapPass> map;
      map->SetRenderType(type);
      vtkNew<vtkRenderPassCollection> passes;
      passes->AddItem(map);
      vtkNew<vtkSequencePass> sequence;
      sequence->SetPasses(passes);
      vtkNew<vtkCameraPass> camera;
      camera->SetDelegatePass(sequence);
      r->SetPass(camera);
    };
  };
  const Image vtkNormals = render(Shading::VTK, build(vtkLightingMapPass::NORMALS));
  ASSERT_GT(labtest::luminanceDeviation(vtkNormals), 10.0);
  const glm::dvec3 n(std::sin(glm::radians(30.0)), 0, std::cos(glm::radians(30.0)));
  const auto term = [&](double base, double spec, double ambient)
  {
    labref::Material material;
    material.base = glm::dvec3(base);
    material.spec = glm::dvec3(spec);
    lablight::LightParameters l = light;
    l.ambient = ambient;
    return labref::shade({ 0, 0, -5 }, n, material, oneLight(l), labref::Model::BlinnPhong).x;
  };
  const double diffuse = term(1, 0, 0);
  const glm::dvec3 luminance(term(1, 0, light.ambient) - diffuse, diffuse, term(0, 1, 0));
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    EXPECT_LE(labtest::maxChannelDifference(render(shading, build(vtkLightingMapPass::NORMALS)), vtkNormals), 1)
      << labtest::shadingName(shading);
    const Image image = render(shading, build(vtkLightingMapPass::LUMINANCE));
    ASSERT_FALSE(image.rgb.empty());
    EXPECT_LE(labtest::offBy(image, cx, cy, luminance), tolerance) << labtest::shadingName(shading);
  }
}

// vtkLightKit's five lights: all drawn, and their ambient terms are the lab's one share.
TEST(VtkPasses, LightKitWorksWhole)
{
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    labtest::FeatureScene scene = labtest::featureScene(shading,
      [](vtkRenderer* r)
      {
        vtkNew<vtkLightKit> kit;
        kit->AddLightsToRenderer(r);
        r->AddActor(labtest::featureActor(labtest::featureQuad(), { 0.6, 0.6, 0.6 }));
      });
    ASSERT_TRUE(scene.window);
    const Image image = labtest::grab(scene.window);
    // The reference from the lights as VTK placed them this frame.
    labref::Lights lights;
    vtkMatrix4x4* view = scene.renderer->GetActiveCamera()->GetModelViewTransformMatrix();
    vtkLightCollection* collection = scene.renderer->GetLights();
    ASSERT_EQ(collection->GetNumberOfItems(), 5);
    collection->InitTraversal();
    while (vtkLight* light = collection->GetNextItem())
    {
      double p[3], f[3];
      light->GetTransformedPosition(p);
      light->GetTransformedFocalPoint(f);
      lablight::Vec3 d;
      for (int r = 0; r < 3; ++r)
      {
        d[r] = view->GetElement(r, 0) * (f[0] - p[0]) + view->GetElement(r, 1) * (f[1] - p[1]) +
          view->GetElement(r, 2) * (f[2] - p[2]);
      }
      const double i = light->GetIntensity();
      const double* c = light->GetDiffuseColor();
      lights.directional.push_back(lablight::directionalLight(
        d, { i * c[0], i * c[1], i * c[2] }, lablight::defaultAmbientStrength / 5, lablight::defaultSpecularStrength));
    }
    labref::Material material;
    material.base = glm::dvec3(0.6);
    const glm::dvec3 expected =
      labref::shade(labtest::eyePoint(cx, cy), { 0, 0, 1 }, material, lights, labref::Model::BlinnPhong);
    EXPECT_LE(labtest::offBy(image, cx, cy, expected), tolerance) << labtest::shadingName(shading);
    for (auto& light : lights.directional)
    {
      light.ambient = lablight::defaultAmbientStrength;
    }
    const glm::dvec3 everyAmbient =
      labref::shade(labtest::eyePoint(cx, cy), { 0, 0, 1 }, material, lights, labref::Model::BlinnPhong);
    EXPECT_GT(labtest::offBy(image, cx, cy, everyAmbient), 20) << "not five ambient terms";
  }
}

TEST(VtkPasses, MoreThanEightDirectionalLightsAreTheFirstEight)
{
  labtest::FeatureScene scene = labtest::featureScene(Shading::Lab,
    [](vtkRenderer* r)
    {
      for (int i = 0; i < 8; ++i)
      {
        r->AddLight(lablight::makeDirectionalLight({ 0, 0, -1 }, { 0.05, 0.05, 0.05 }));
      }
      r->AddLight(lablight::makeDirectionalLight({ 0, 0, -1 }, { 1, 1, 1 })); // the ninth: dropped
      r->AddActor(labtest::featureActor(labtest::featureQuad(), { 1, 1, 1 }));
    });
  ASSERT_TRUE(scene.window);
  labref::Lights lights;
  for (int i = 0; i < 8; ++i)
  {
    lights.directional.push_back(lablight::directionalLight({ 0, 0, -1 }, { 0.05, 0.05, 0.05 }));
  }
  labref::Material material;
  EXPECT_LE(labtest::offBy(labtest::grab(scene.window), cx, cy,
              labref::shade({ 0, 0, -5 }, { 0, 0, 1 }, material, lights, labref::Model::BlinnPhong)),
    tolerance);
}

// Hardware picking finds the right prop and cell under the lab's shading, and a mapper's
// selection highlight shows its selection colour (it rendered black).
TEST(VtkPasses, PickingAndSelectionHighlights)
{
  vtkIdType vtkPickedCell = -1;
  for (Shading shading : { Shading::VTK, Shading::Lab })
  {
    vtkActor* right = nullptr;
    labtest::FeatureScene scene = labtest::featureScene(shading,
      [&right](vtkRenderer* r)
      {
        r->AddLight(lablight::makeDirectionalLight({ 0, 0, -1 }));
        auto leftActor = labtest::featureActor(labtest::featureQuad(true, 4), { 0.5, 0.5, 0.5 });
        leftActor->SetPosition(-1.1, 0, 0);
        leftActor->SetScale(0.5);
        auto rightActor = labtest::featureActor(labtest::featureQuad(true, 4), { 0.5, 0.5, 0.5 });
        rightActor->SetPosition(1.1, 0, 0);
        rightActor->SetScale(0.5);
        rightActor->GetProperty()->SetSelectionColor(1, 0, 1, 1);
        vtkNew<vtkSelection> selection;
        vtkNew<vtkSelectionNode> node;
        node->SetFieldType(vtkSelectionNode::CELL);
        node->SetContentType(vtkSelectionNode::INDICES);
        vtkNew<vtkIdTypeArray> ids;
        for (vtkIdType id = 0; id < 16; ++id)
        {
          ids->InsertNextValue(id);
        }
        node->SetSelectionList(ids);
        selection->AddNode(node);
        rightActor->GetMapper()->SetSelection(selection);
        r->AddActor(leftActor);
        r->AddActor(rightActor);
        right = rightActor;
      });
    ASSERT_TRUE(scene.window);
    const Image image = labtest::grab(scene.window);
    int magenta = 0;
    for (int y = 0; y < image.height; ++y)
    {
      for (int x = image.width / 2; x < image.width; ++x)
      {
        const std::uint8_t* p = image.at(x, y);
        magenta += p[0] > 200 && p[1] < 60 && p[2] > 200 ? 1 : 0;
      }
    }
    EXPECT_GT(magenta, 40) << labtest::shadingName(shading) << ": the selection colour shows";

    vtkNew<vtkHardwareSelector> selector;
    selector->SetRenderer(scene.renderer);
    selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
    const int x = 120, y = labtest::featureHeight - 1 - cy; // display coordinates: y up
    selector->SetArea(x, y, x, y);
    vtkSmartPointer<vtkSelection> picked = vtkSmartPointer<vtkSelection>::Take(selector->Select());
    ASSERT_EQ(picked->GetNumberOfNodes(), 1u) << labtest::shadingName(shading);
    vtkSelectionNode* node = picked->GetNode(0);
    EXPECT_EQ(node->GetProperties()->Get(vtkSelectionNode::PROP()), right) << labtest::shadingName(shading);
    auto* cells = vtkIdTypeArray::SafeDownCast(node->GetSelectionList());
    ASSERT_TRUE(cells && cells->GetNumberOfTuples() == 1);
    if (shading == Shading::VTK)
    {
      vtkPickedCell = cells->GetValue(0);
    }
    EXPECT_EQ(cells->GetValue(0), vtkPickedCell) << labtest::shadingName(shading) << ": the cell VTK picks";
  }
}

// Composite data: every block lab-shaded, with its block colour as Kd.
TEST(VtkPasses, CompositeDataBlocksAreLabShaded)
{
  const glm::dvec3 left(0.9, 0.3, 0.2), rightColour(0.2, 0.4, 0.9);
  const lablight::LightParameters light = lablight::directionalLight({ 0.2, -0.3, -1 });
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image image = render(shading,
      [&](vtkRenderer* r)
      {
        r->AddLight(lablight::makeLight(light));
        vtkNew<vtkMultiBlockDataSet> blocks;
        blocks->SetNumberOfBlocks(2);
        for (unsigned b = 0; b < 2; ++b)
        {
          auto quad = labtest::featureQuad();
          vtkNew<vtkPolyData> moved;
          moved->DeepCopy(quad);
          for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
          {
            double p[3];
            moved->GetPoint(i, p);
            moved->GetPoints()->SetPoint(i, p[0] * 0.5 + (b == 0 ? -0.6 : 0.6), p[1] * 0.5, 0);
          }
          blocks->SetBlock(b, moved);
        }
        auto actor = compositeActor(blocks);
        auto* mapper = vtkCompositePolyDataMapper2::SafeDownCast(actor->GetMapper());
        const double l[3] = { left.x, left.y, left.z }, rc[3] = { rightColour.x, rightColour.y, rightColour.z };
        mapper->SetBlockColor(1, l); // flat indices: 0 is the multiblock itself
        mapper->SetBlockColor(2, rc);
        r->AddActor(actor);
      });
    ASSERT_FALSE(image.rgb.empty());
    for (auto [x, y, kd] : { std::tuple{ 50, cy, left }, std::tuple{ 110, cy, rightColour } })
    {
      EXPECT_LE(labtest::offBy(image, x, y, facingReference(kd, light, labtest::eyePoint(x, y))), tolerance)
        << labtest::shadingName(shading) << " at " << x;
    }
  }
}

// Composite data's blocks get the diffuse map (a uniform texel, so any coordinate reads it).
TEST(VtkPasses, CompositeDataGetsItsMaps)
{
  const lablight::LightParameters light = lablight::directionalLight({ 0.2, -0.3, -1 }, { 0.7, 0.7, 0.7 });
  labtest::Checker uniform;
  uniform.even = uniform.odd = { 102, 255, 51 };
  const glm::dvec3 texel(0.4, 1.0, 0.2);
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image image = render(shading,
      [&](vtkRenderer* r)
      {
        r->AddLight(lablight::makeLight(light));
        vtkNew<vtkMultiBlockDataSet> blocks;
        blocks->SetNumberOfBlocks(1);
        blocks->SetBlock(0, labtest::featureQuad());
        auto actor = compositeActor(blocks);
        actor->GetProperty()->SetTexture("diffuseTexture", labtest::makeCheckerTexture(uniform));
        r->AddActor(actor);
      });
    ASSERT_FALSE(image.rgb.empty());
    EXPECT_LE(labtest::offBy(image, 50, 40, facingReference(texel, light, labtest::eyePoint(50, 40))), tolerance)
      << labtest::shadingName(shading);
  }
}

// vtkGlyph3DMapper's instanced glyphs: lab-shaded like a single quad.
TEST(VtkPasses, GlyphsAreLabShaded)
{
  const lablight::LightParameters light = lablight::directionalLight({ -0.2, 0.1, -1 }, { 0.6, 0.6, 0.6 });
  const glm::dvec3 kd(0.6, 0.8, 0.4);
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image image = render(shading,
      [&](vtkRenderer* r)
      {
        r->AddLight(lablight::makeLight(light));
        vtkNew<vtkPoints> points;
        points->InsertNextPoint(-0.6, 0, 0);
        points->InsertNextPoint(0.6, 0, 0);
        vtkNew<vtkPolyData> centres;
        centres->SetPoints(points);
        vtkNew<vtkUnsignedCharArray> colours; // each glyph's colour is its Kd, as in VTK's shading
        colours->SetNumberOfComponents(3);
        for (int i = 0; i < 2; ++i)
        {
          colours->InsertNextTuple3(153, 204, 102);
        }
        centres->GetPointData()->SetScalars(colours);
        vtkNew<vtkGlyph3DMapper> mapper;
        mapper->SetInputData(centres);
        mapper->SetSourceData(labtest::featureQuad());
        mapper->SetScaleFactor(0.4); // glyphs 0.8 wide: x from -1 to -0.2 and 0.2 to 1
        mapper->SetColorModeToDirectScalars();
        vtkNew<vtkActor> actor;
        actor->SetMapper(mapper);
        actor->GetProperty()->SetSpecular(1);
        actor->GetProperty()->SetSpecularPower(32);
        r->AddActor(actor);
      });
    ASSERT_FALSE(image.rgb.empty());
    const int x = 53; // on the left glyph, world x -0.6
    EXPECT_LE(labtest::offBy(image, x, cy, facingReference(kd, light, labtest::eyePoint(x, cy))), tolerance)
      << labtest::shadingName(shading);
  }
}

// Opacity below 1 with depth peeling: the front quad's lab colour blended over the back's.
TEST(VtkPasses, TranslucencyWithDepthPeeling)
{
  const lablight::LightParameters light = lablight::directionalLight({ 0, 0, -1 });
  const glm::dvec3 front(0.9, 0.2, 0.2), back(0.2, 0.2, 0.9);
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    const Image image = render(shading,
      [&](vtkRenderer* r)
      {
        r->GetRenderWindow()->SetAlphaBitPlanes(1);
        r->GetRenderWindow()->SetMultiSamples(0);
        r->SetUseDepthPeeling(1);
        r->SetMaximumNumberOfPeels(8);
        r->SetOcclusionRatio(0);
        r->AddLight(lablight::makeLight(light));
        auto backActor = labtest::featureActor(labtest::featureQuad(), back);
        backActor->SetPosition(0, 0, -0.5);
        auto frontActor = labtest::featureActor(labtest::featureQuad(), front);
        frontActor->GetProperty()->SetOpacity(0.5);
        r->AddActor(backActor);
        r->AddActor(frontActor);
      });
    ASSERT_FALSE(image.rgb.empty());
    const glm::dvec3 expected =
      0.5 * facingReference(front, light, { 0, 0, -5 }) + 0.5 * facingReference(back, light, { 0, 0, -5.5 });
    EXPECT_LE(labtest::offBy(image, cx, cy, expected), tolerance + 1) << labtest::shadingName(shading);
  }
}
