// What MTL files mean as their authors wrote them (lab8-lighting.md): no Ks is Ks 0, illum 0
// is Kd alone and unlit, illum 1 has no specular term; every pixel of a quad imported from a
// written OBJ against the CPU reference, on every backend.
#include "LabFeatureScene.h"
#include "LabLights.h"
#include "LabObjTestFolder.h"
#include "LabShading.h"

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
// The bar: 99% of the quad's pixels within 3/255, but for two pixels along its edge
// (half covered, then blurred by FXAA); a pixel is 0.022 wide there.
constexpr double tolerance = 3.0;
constexpr double edge = 0.05;
constexpr double fractionWithin = 0.99;

const lablight::LightParameters frontLight = lablight::directionalLight({ 0, 0, -1 }, { 0.9, 0.9, 0.9 }, 0.2, 0.5);
const glm::dvec3 kd(0.8, 0.5, 0.3);
constexpr std::uint8_t texel = 160; // the diffuse map's every channel

// The feature scene's quad, -1..1 at z = 0 facing +z, textured by one map.
const char* quad = "mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                   "usemtl m\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";

class MtlMeanings : public labtest::ObjTestFolder
{
protected:
  /// The quad of material `mtl` (its map_Kd a uniform image of `texel`), under the front light.
  labtest::Image render(
    const std::string& mtl, lablight::ColorSpace colorSpace = lablight::ColorSpace::Linear, bool shadows = false)
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(2, 2, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    std::fill_n(static_cast<std::uint8_t*>(image->GetScalarPointer()), 12, texel);
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName((this->Folder / "kd.png").string().c_str());
    writer->Write();
    this->write("m.mtl", mtl);
    this->Importer = this->importText(quad);
    EXPECT_EQ(this->Importer->GetErrorMessage(), "");
    labtest::FeatureScene scene = labtest::featureScene(labtest::Shading::Lab,
      [this](vtkRenderer* renderer)
      {
        renderer->AddLight(lablight::makeLight(frontLight));
        for (vtkActor* actor : this->Importer->GetImportedActors())
        {
          renderer->AddActor(actor);
        }
      });
    if (!scene.window)
    {
      return {};
    }
    lablight::setLabLook(scene.renderer, { lablight::ShadingModel::BlinnPhong, true, colorSpace });
    lablight::setShadows(scene.renderer, shadows);
    return labtest::grab(scene.window);
  }

  vtkSmartPointer<vtkLabOBJImporter> Importer;
};

/// The fraction of the quad's pixels within the tolerance of `expected` at their eye point.
template <typename Expected>
double fractionMatching(const labtest::Image& image, Expected expected, double& worst)
{
  int inside = 0;
  int matching = 0;
  worst = 0;
  for (int y = 0; y < labtest::featureHeight; ++y)
  {
    for (int x = 0; x < labtest::featureWidth; ++x)
    {
      const glm::dvec3 p = labtest::eyePoint(x, y);
      if (std::abs(p.x) > 1 - edge || std::abs(p.y) > 1 - edge)
      {
        continue;
      }
      ++inside;
      const double off = labtest::offBy(image, x, y, expected(p));
      matching += off <= tolerance;
      worst = std::max(worst, off);
    }
  }
  EXPECT_GT(inside, 5000) << "the quad fills most of the window";
  return inside > 0 ? double(matching) / inside : 0;
}

glm::dvec3 lit(const glm::dvec3& p, const glm::dvec3& spec)
{
  labref::Lights lights;
  lights.directional.push_back(frontLight);
  labref::Material material;
  material.base = kd * (texel / 255.0);
  material.spec = spec;
  return labref::shade(p, { 0, 0, 1 }, material, lights, labref::Model::BlinnPhong);
}

const std::string material = "newmtl m\nKd 0.8 0.5 0.3\nmap_Kd kd.png\n";
}

TEST_F(MtlMeanings, NoKsIsNoHighlight)
{
  const labtest::Image image = this->render(material);
  ASSERT_GT(image.width, 0);
  double worst = 0;
  EXPECT_GE(fractionMatching(image, [](const glm::dvec3& p) { return lit(p, glm::dvec3(0.0)); }, worst), fractionWithin)
    << "worst " << worst;
  // The old default Ks 1 put a highlight of over 30/255 in the middle.
  EXPECT_GT(labtest::offBy(image, labtest::featureWidth / 2, labtest::featureHeight / 2,
              lit(labtest::eyePoint(labtest::featureWidth / 2, labtest::featureHeight / 2), glm::dvec3(1.0))),
    30);
}

TEST_F(MtlMeanings, Illum2AndNoIllumAreTheWholeFormula)
{
  for (const char* illum : { "", "illum 2\n", "illum 7\n" })
  {
    const labtest::Image image = this->render(material + "Ks 0.6 0.6 0.6\n" + illum);
    ASSERT_GT(image.width, 0);
    double worst = 0;
    EXPECT_GE(
      fractionMatching(image, [](const glm::dvec3& p) { return lit(p, glm::dvec3(0.6)); }, worst), fractionWithin)
      << "'" << illum << "': worst " << worst;
  }
}

TEST_F(MtlMeanings, Illum1DropsTheSpecularTerm)
{
  const labtest::Image image = this->render(material + "Ks 0.6 0.6 0.6\nillum 1\n");
  ASSERT_GT(image.width, 0);
  double worst = 0;
  EXPECT_GE(fractionMatching(image, [](const glm::dvec3& p) { return lit(p, glm::dvec3(0.0)); }, worst), fractionWithin)
    << "worst " << worst;
}

// Kd x texel as written, in either colour space: no light, no decoding; with shadow maps
// on too (the unlit quad is drawn, and casts into the maps).
TEST_F(MtlMeanings, Illum0IsKdAloneUnlit)
{
  for (const lablight::ColorSpace space : { lablight::ColorSpace::Linear, lablight::ColorSpace::SRGB })
  {
    for (const bool shadows : { false, true })
    {
      const labtest::Image image = this->render(material + "Ks 0.6 0.6 0.6\nillum 0\n", space, shadows);
      ASSERT_GT(image.width, 0);
      double worst = 0;
      EXPECT_GE(fractionMatching(image, [](const glm::dvec3&) { return kd * (texel / 255.0); }, worst), fractionWithin)
        << "colour space " << int(space) << (shadows ? ", shadows" : "") << ": worst " << worst;
    }
  }
}

// An OBJ without any MTL keeps the lab's Ks 1; its material's other values are the lab's too.
TEST_F(MtlMeanings, NoMtlAtAllKeepsKsOne)
{
  auto importer = this->importText("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_EQ(importer->GetImportedActors().size(), 1u) << importer->GetErrorMessage();
  vtkProperty* property = labtest::propertyOf(importer, 0);
  EXPECT_DOUBLE_EQ(property->GetSpecularColor()[0], 1);
  EXPECT_DOUBLE_EQ(property->GetSpecular(), 1);
  EXPECT_TRUE(property->GetLighting());
}

// Stellarium's own keys are skipped, and said so only as details (lablight --verbose).
TEST_F(MtlMeanings, StellariumsKeysAreDetailsOnly)
{
  this->write("m.mtl", "newmtl m\nKd 1 1 1\nbAlphatest 1\nbBackface 1\n");
  auto importer = this->importText("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n");
  ASSERT_EQ(importer->GetImportedActors().size(), 1u) << importer->GetErrorMessage();
  EXPECT_TRUE(importer->GetWarnings().empty()) << labtest::joined(importer->GetWarnings());
  EXPECT_EQ(importer->GetDetails(),
    (std::vector<std::string>{ "m.mtl: line 3: 'bAlphatest' skipped", "m.mtl: line 4: 'bBackface' skipped" }));
}
