// Only maps that can cut a surface out give the lab's shader its discard (LabCutouts.h): an
// opaque map keeps llvmpipe's early depth test. The scan of each image, and the shader that
// the lab's mapper compiles for an opaque map and for one with a cut-out texel.
#include "LabCheckerTexture.h"
#include "LabCutouts.h"
#include "LabTestSupport.h"
#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <string>

namespace
{
// A 4x4 image of `components` unsigned chars, all 255 but the last texel's alpha.
vtkSmartPointer<vtkTexture> texture(int components, int lastAlpha)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, components);
  auto* colours = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  colours->Fill(255);
  colours->SetComponent(15, components - 1, lastAlpha);
  auto result = vtkSmartPointer<vtkTexture>::New();
  result->SetInputData(image);
  return result;
}

TEST(Cutouts, AlphaUnderHalfCutsOutAndAlphaOfHalfOrMoreDoesNot)
{
  EXPECT_FALSE(lablight::mayCutOut(nullptr));
  EXPECT_FALSE(lablight::mayCutOut(texture(3, 0))) << "RGB has no alpha";
  EXPECT_FALSE(lablight::mayCutOut(texture(1, 0))) << "luminance has no alpha";
  EXPECT_FALSE(lablight::mayCutOut(texture(4, 255)));
  EXPECT_FALSE(lablight::mayCutOut(texture(4, 128))) << "128/255 is over 0.5, and so is any mix of it with 255";
  EXPECT_TRUE(lablight::mayCutOut(texture(4, 127)));
  EXPECT_TRUE(lablight::mayCutOut(texture(2, 0))) << "luminance and alpha";
}

TEST(Cutouts, ImagesThatDoNotSayAreTakenToCutOut)
{
  vtkNew<vtkTexture> unread;
  EXPECT_TRUE(lablight::mayCutOut(unread)) << "no image yet";
  auto mapped = texture(4, 255);
  mapped->SetColorModeToMapScalars();
  EXPECT_TRUE(lablight::mayCutOut(mapped)) << "its colours come from a lookup table";
  vtkNew<vtkImageData> floats;
  floats->SetDimensions(2, 2, 1);
  floats->AllocateScalars(VTK_FLOAT, 4);
  vtkNew<vtkTexture> floating;
  floating->SetInputData(floats);
  EXPECT_TRUE(lablight::mayCutOut(floating));
}

TEST(Cutouts, AChangedImageIsScannedAgain)
{
  auto map = texture(4, 255);
  ASSERT_FALSE(lablight::mayCutOut(map));
  auto* colours = map->GetInput()->GetPointData()->GetScalars();
  colours->SetComponent(0, 3, 10);
  colours->Modified();
  EXPECT_TRUE(lablight::mayCutOut(map));
}

// The fragment shader the lab's mapper draws a textured quad with, alone in the window.
std::string fragmentShaderFor(vtkTexture* map)
{
  auto window = labtest::startWindow(64, 64);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkPlaneSource> quad;
  vtkNew<vtkLabPolyDataMapper> mapper;
  mapper->SetInputConnection(quad->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetTexture(map);
  renderer->AddActor(actor);
  vtkNew<vtkLight> light;
  renderer->AddLight(light);
  renderer->ResetCamera();
  std::string source;
  vtkNew<vtkCallbackCommand> compiled; // the mapper passes the program it draws with
  compiled->SetClientData(&source);
  compiled->SetCallback([](vtkObject*, unsigned long, void* source, void* program)
    { *static_cast<std::string*>(source) = static_cast<vtkShaderProgram*>(program)->GetFragmentShader()->GetSource(); });
  mapper->AddObserver(vtkCommand::UpdateShaderEvent, compiled);
  window->Render();
  return source;
}

TEST(Cutouts, OnlyAMapThatCutsOutGivesTheShaderItsDiscard)
{
  labtest::Checker opaque;
  opaque.even = { 200, 40, 40 };
  opaque.odd = { 40, 40, 200 };
  const std::string plain = fragmentShaderFor(labtest::makeCheckerTexture(opaque));
  ASSERT_NE(plain.find("labCutout"), std::string::npos) << "not the lab's shader";
  EXPECT_EQ(plain.find("#define LAB_CUTOUT"), std::string::npos) << "its discard is compiled in";
  labtest::Checker cut = opaque;
  cut.oddAlpha = 0;
  const std::string cutting = fragmentShaderFor(labtest::makeCheckerTexture(cut));
  EXPECT_NE(cutting.find("#define LAB_CUTOUT"), std::string::npos) << "its discard is left out";
}
}
