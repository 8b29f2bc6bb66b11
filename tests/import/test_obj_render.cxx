// spider.obj renders with its diffuse maps: its brown wood and skin textures make it
// far more coloured than the near-grey Kd of the same model with its maps taken off.
#include "LabImportSummary.h"
#include "LabTestSupport.h"

#include <vtkActor.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace
{
/// How coloured the model's pixels are, against how bright: the mean of (max - min
/// channel) over the mean of the max channel, over the pixels that are not black.
double relativeChroma(const labtest::Image& image, size_t& pixels)
{
  double chroma = 0;
  double value = 0;
  pixels = 0;
  for (int y = 0; y < image.height; ++y)
  {
    for (int x = 0; x < image.width; ++x)
    {
      const std::uint8_t* p = image.at(x, y);
      const int high = std::max({ p[0], p[1], p[2] });
      if (high == 0)
      {
        continue;
      }
      ++pixels;
      chroma += high - std::min({ p[0], p[1], p[2] });
      value += high;
    }
  }
  return pixels > 0 ? chroma / value : 0;
}
}

TEST(ObjRender, SpiderIsTextured)
{
  vtkSmartPointer<vtkRenderWindow> window = labtest::startWindow(400, 300);
  ASSERT_NE(window, nullptr);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);
  vtkNew<vtkLabOBJImporter> importer;
  importer->SetFileName("/usr/share/assimp/models/OBJ/spider.obj");
  importer->SetRenderWindow(window);
  importer->Update();
  ASSERT_EQ(importer->GetErrorMessage(), "");
  renderer->ResetCamera();
  size_t texturedPixels = 0;
  const double textured = relativeChroma(labtest::grab(window), texturedPixels);

  for (vtkActor* actor : importer->GetImportedActors())
  {
    actor->SetTexture(nullptr);
    actor->GetProperty()->RemoveAllTextures();
  }
  size_t plainPixels = 0;
  const double plain = relativeChroma(labtest::grab(window), plainPixels);
  EXPECT_GT(texturedPixels, 5000u) << "the spider fills a good part of the image";
  EXPECT_NEAR(double(texturedPixels), double(plainPixels), 0.01 * plainPixels) << "same silhouette";
  EXPECT_GT(textured, 2 * plain) << "textured " << textured << ", untextured " << plain;
}
