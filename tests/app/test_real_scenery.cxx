// A real scene as its authors meant it: Stellarium's Sterngarten (SketchUp's OBJ and MTL, Z
// up), fetched from Debian's stellarium-data by scripts/fetch-test-data (the fixture in
// tests/app/CMakeLists.txt); skipped only where that package could not be downloaded. Its
// bushes' MTL gives no Ks (`#Ks 0.33` is commented out): seen from the front with +z up
// under a white headlight, the nearest one no longer sparkles.
#include "LabLights.h"
#include "LabSceneBuilder.h"
#include "LabShading.h"
#include "LabTestSupport.h"
#include "vtkLabOBJImporter.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
const fs::path sterngarten =
  fs::path(LABLIGHT_TEST_DATA) / "stellarium/usr/share/stellarium/scenery3d/Sterngarten";
// The scenery its scenery3d.ini names.
const fs::path scenery = sterngarten / "Sterngarten_Wien_innerArea-optimized.obj";
const std::set<std::string> bushes = { "hawthorne", "abedul", "Vegetation_Juniper2" };

/// Pixels of the bushes near white (every channel at 230 or more): a highlight, as their
/// maps' darkest-to-brightest greens never come near.
size_t sparkles(const labtest::Image& image)
{
  size_t count = 0;
  for (size_t i = 0; i < image.rgb.size(); i += 3)
  {
    count += std::min({ image.rgb[i], image.rgb[i + 1], image.rgb[i + 2] }) >= 230;
  }
  return count;
}
}

TEST(RealScenery, SterngartensNearestBushesDoNotSparkle)
{
  if (!fs::is_regular_file(scenery))
  {
    GTEST_SKIP() << "stellarium-data could not be fetched into " << LABLIGHT_TEST_DATA;
  }
  vtkSmartPointer<vtkRenderWindow> window = labtest::startWindow(640, 360);
  ASSERT_TRUE(window);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->AutomaticLightCreationOff();
  window->AddRenderer(renderer);
  vtkNew<vtkLabOBJImporter> importer;
  importer->SetFileName(scenery.string().c_str());
  importer->Update();
  ASSERT_EQ(importer->GetErrorMessage(), "");
  std::vector<vtkActor*> found;
  for (vtkActor* actor : importer->GetImportedActors())
  {
    if (bushes.count(actor->GetProperty()->GetMaterialName()) > 0)
    {
      found.push_back(actor);
      renderer->AddActor(actor);
      const double* ks = actor->GetProperty()->GetSpecularColor();
      EXPECT_EQ(ks[0] + ks[1] + ks[2], 0) << actor->GetProperty()->GetMaterialName() << ": no Ks in its MTL";
    }
  }
  ASSERT_EQ(found.size(), bushes.size());
  // A white headlight at full specular strength: a highlight, where there is one, faces the
  // camera at its brightest.
  lablight::LightParameters headlight = lablight::directionalLight({ 0, 0, -1 }, { 1, 1, 1 }, 0.2, 1.0);
  headlight.followCamera = true;
  renderer->AddLight(lablight::makeLight(headlight));
  ASSERT_EQ(lablight::applyLabShading(renderer), 0);
  lablight::CameraSpec camera;
  camera.upAxis = lablight::Vec3{ 0, 0, 1 };
  lablight::placeCamera(camera, renderer);
  // Closer, to the bush nearest that view: what lies within 2 m of its nearest point.
  const glm::dvec3 eye = glm::make_vec3(renderer->GetActiveCamera()->GetPosition());
  std::vector<glm::dvec3> points;
  for (vtkActor* actor : found)
  {
    vtkPolyData* mesh = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      points.push_back(glm::make_vec3(mesh->GetPoint(i)));
    }
  }
  const glm::dvec3 nearest = *std::min_element(points.begin(), points.end(),
    [&eye](const glm::dvec3& a, const glm::dvec3& b) { return glm::distance(a, eye) < glm::distance(b, eye); });
  double bounds[6] = { nearest.x, nearest.x, nearest.y, nearest.y, nearest.z, nearest.z };
  for (const glm::dvec3& p : points)
  {
    if (glm::distance(p, nearest) < 2)
    {
      for (int k = 0; k < 3; ++k)
      {
        bounds[2 * k] = std::min(bounds[2 * k], p[k]);
        bounds[2 * k + 1] = std::max(bounds[2 * k + 1], p[k]);
      }
    }
  }
  renderer->ResetCamera(bounds);
  const labtest::Image image = labtest::grab(window);
  EXPECT_GT(labtest::luminanceDeviation(image), 5) << "the bushes are in the picture";
  EXPECT_EQ(sparkles(image), 0u);
  // What the old Ks 1 made of them: the test sees it.
  for (vtkActor* actor : found)
  {
    actor->GetProperty()->SetSpecularColor(1, 1, 1);
  }
  const labtest::Image old = labtest::grab(window);
  EXPECT_GT(sparkles(old), 50u) << "a Ks of 1 sparkled";
}
