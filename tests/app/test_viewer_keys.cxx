// The interactive keys, sent as key events to a real interactor on an X window (Xvfb):
// each changes the viewer's state and what the window shows.
#include "LabSceneBuilder.h"
#include "LabTestSupport.h"
#include "LabViewer.h"
#include "vtkLabInteractorStyle.h"
#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkMapper.h>

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using lablight::ShadingModel;

namespace
{
class ViewerKeys : public ::testing::Test
{
protected:
  void SetUp() override
  {
    lablight::RenderWindowStart start = lablight::startRenderWindow(lablight::Backend::X, true);
    ASSERT_TRUE(start.window) << start.error;
    this->window = start.window;
    this->window->SetSize(320, 180);
    this->window->AddRenderer(this->renderer);
    const lablight::Scene scene = lablight::loadScene(labtest::sourcePath(this->scenePath()));
    this->built = lablight::buildScene(scene, this->renderer, lablight::quietImport());
    this->viewer = std::make_unique<lablight::LabViewer>(this->renderer, this->built, scene.camera);
    ASSERT_EQ(this->viewer->shading(), ShadingModel::BlinnPhong) << "the scene's model, by default";
    ASSERT_TRUE(this->viewer->maps());
    this->viewer->showOverlays();
    this->style->SetViewer(this->viewer.get());
    this->style->SetMessages(&this->messages);
    this->interactor->SetInteractorStyle(this->style);
    this->interactor->SetRenderWindow(this->window);
    this->interactor->Initialize();
    this->before = labtest::grab(this->window);
  }

  virtual std::string scenePath() const { return "data/scenes/lab8.json"; }

  // What an X key press delivers: a key press, then a character.
  void press(const char* keySym, char code = 0)
  {
    this->interactor->SetKeyEventInformation(0, 0, code, 1, keySym);
    this->interactor->InvokeEvent(vtkCommand::KeyPressEvent);
    this->interactor->InvokeEvent(vtkCommand::CharEvent);
  }

  bool changed() { return labtest::fractionDifferent(this->before, labtest::grab(this->window), 4) > 0.005; }

  vtkSmartPointer<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkLabInteractorStyle> style;
  lablight::BuiltScene built;
  std::unique_ptr<lablight::LabViewer> viewer;
  std::ostringstream messages;
  labtest::Image before;
};
}

// The scientific demo: an isosurface coloured by radius, with its scalar bar.
class ViewerDataKeys : public ViewerKeys
{
protected:
  std::string scenePath() const override { return "data/scenes/wavelet.json"; }
};

TEST_F(ViewerDataKeys, CCyclesTheArraysKTheColormapsVTheScalarBar)
{
  ASSERT_EQ(this->built.data.size(), 1u);
  EXPECT_EQ(this->viewer->scalars(), "point:radius");
  EXPECT_NE(this->viewer->legend().find("colour: point:radius (viridis)"), std::string::npos) << this->viewer->legend();
  this->press("c", 'c'); // after radius, the last of its arrays: no colouring
  EXPECT_EQ(this->viewer->scalars(), "");
  EXPECT_FALSE(this->viewer->scalarBar()) << "no array, no bar";
  EXPECT_TRUE(this->changed());
  this->press("c", 'c');
  EXPECT_EQ(this->viewer->scalars(), "point:RTData");
  this->press("C", 'C');
  EXPECT_EQ(this->viewer->scalars(), "point:radius");
  this->press("v", 'v');
  EXPECT_TRUE(this->viewer->scalarBar());
  this->before = labtest::grab(this->window);
  this->press("k", 'k');
  EXPECT_EQ(this->viewer->colormap(), lablight::Colormap::Inferno);
  EXPECT_TRUE(this->changed());
  vtkMapper* mapper = this->viewer->builtData().front().built.actors.front()->GetMapper();
  EXPECT_EQ(std::string(mapper->GetArrayName()), "radius");
  EXPECT_TRUE(vtkLabPolyDataMapper::SafeDownCast(mapper)) << "rebuilt under the lab shading";
  this->press("v", 'v');
  EXPECT_FALSE(this->viewer->scalarBar());
}

TEST_F(ViewerKeys, BSwitchesBlinnPhongAndPhong)
{
  this->press("b", 'b');
  EXPECT_EQ(this->viewer->shading(), ShadingModel::Phong);
  EXPECT_TRUE(this->changed());
  this->press("B", 'B');
  EXPECT_EQ(this->viewer->shading(), ShadingModel::BlinnPhong);
  EXPECT_EQ(labtest::maxChannelDifference(this->before, labtest::grab(this->window)), 0);
}

TEST_F(ViewerKeys, MSwitchesTheMaps)
{
  this->press("m", 'm');
  EXPECT_FALSE(this->viewer->maps());
  EXPECT_TRUE(this->changed());
  EXPECT_NE(this->viewer->legend().find("maps off"), std::string::npos);
}

TEST_F(ViewerKeys, DSwitchesShadowsAndGTheColourSpace)
{
  this->press("d", 'd');
  EXPECT_TRUE(this->viewer->shadows());
  EXPECT_TRUE(this->changed()) << "the crates' shadows";
  EXPECT_NE(this->viewer->legend().find("shadows"), std::string::npos);
  this->press("d", 'd');
  EXPECT_FALSE(this->viewer->shadows());
  EXPECT_EQ(labtest::maxChannelDifference(this->before, labtest::grab(this->window)), 0);
  this->press("g", 'g');
  EXPECT_EQ(this->viewer->colorSpace(), lablight::ColorSpace::SRGB);
  EXPECT_TRUE(this->changed());
  EXPECT_NE(this->viewer->legend().find("sRGB"), std::string::npos);
  this->press("g", 'g');
  EXPECT_EQ(labtest::maxChannelDifference(this->before, labtest::grab(this->window)), 0);
}

TEST_F(ViewerKeys, DigitsSwitchLightsAndTheirMarkers)
{
  ASSERT_EQ(this->viewer->lightCount(), 3u);
  this->press("2", '2');
  EXPECT_FALSE(this->viewer->lightOn(1));
  EXPECT_FALSE(this->built.markers[1]->GetVisibility());
  EXPECT_TRUE(this->changed());
  this->press("3", '3'); // a lab key, not VTK's stereo switch
  EXPECT_FALSE(this->viewer->lightOn(2));
  EXPECT_FALSE(this->window->GetStereoRender());
  this->press("9", '9'); // no ninth light: nothing happens
  this->press("2", '2');
  this->press("3", '3');
  EXPECT_TRUE(this->viewer->lightOn(1));
  EXPECT_EQ(labtest::maxChannelDifference(this->before, labtest::grab(this->window)), 0);
}

TEST_F(ViewerKeys, TabArrowsAndPagesMoveTheSelectedPointLight)
{
  EXPECT_EQ(this->viewer->selectedLight(), 1) << "the first point light";
  this->press("Tab", '\t');
  EXPECT_EQ(this->viewer->selectedLight(), 2);
  vtkLight* light = this->built.lights[2];
  const double x = light->GetPosition()[0];
  const double y = light->GetPosition()[1];
  this->press("Right");
  this->press("Prior");
  const double step = 0.02 * this->built.size;
  EXPECT_NEAR(light->GetPosition()[0], x + step, 1e-9);
  EXPECT_NEAR(light->GetPosition()[1], y + step, 1e-9);
  EXPECT_NEAR(this->built.markers[2]->GetPosition()[0], x + step, 1e-9) << "the marker follows";
  EXPECT_TRUE(this->changed());
  this->press("Tab", '\t');
  EXPECT_EQ(this->viewer->selectedLight(), 1) << "Tab skips the directional light";
}

TEST_F(ViewerKeys, PlusAndMinusStepTheOgreRow)
{
  EXPECT_EQ(this->viewer->rangeRow(1), 3) << "range 32 is the fourth row";
  this->press("plus", '+');
  EXPECT_EQ(this->viewer->rangeRow(1), 4);
  double k[3];
  this->built.lights[1]->GetAttenuationValues(k);
  EXPECT_DOUBLE_EQ(k[1], 0.09);
  EXPECT_DOUBLE_EQ(k[2], 0.032);
  EXPECT_TRUE(this->changed());
  EXPECT_NE(this->viewer->legend().find("range 50"), std::string::npos) << this->viewer->legend();
  for (int i = 0; i < 20; ++i)
  {
    this->press("minus", '-');
  }
  EXPECT_EQ(this->viewer->rangeRow(1), 0) << "the first row is the last step down";
}

TEST_F(ViewerKeys, RResetsTheCameraToTheScenes)
{
  const double* start = this->renderer->GetActiveCamera()->GetPosition();
  const double x = start[0];
  const double z = start[2];
  this->renderer->GetActiveCamera()->Azimuth(40);
  this->press("r", 'r');
  EXPECT_NEAR(this->renderer->GetActiveCamera()->GetPosition()[0], x, 1e-9);
  EXPECT_NEAR(this->renderer->GetActiveCamera()->GetPosition()[2], z, 1e-9);
  EXPECT_EQ(labtest::maxChannelDifference(this->before, labtest::grab(this->window)), 0);
}

TEST_F(ViewerKeys, SSavesAScreenshotAndHShowsTheKeys)
{
  const fs::path folder = fs::temp_directory_path() / ("lablight-keys-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const fs::path previous = fs::current_path();
  fs::current_path(folder);
  this->press("s", 's');
  this->press("s", 's');
  fs::current_path(previous);
  EXPECT_EQ(this->messages.str(), "lablight: lablight-1.png\nlablight: lablight-2.png\n");
  ASSERT_TRUE(fs::exists(folder / "lablight-2.png"));
  const labtest::Image shot = labtest::readPng((folder / "lablight-1.png").string());
  EXPECT_EQ(shot.width, 320);
  EXPECT_EQ(labtest::maxChannelDifference(shot, this->before), 0);
  fs::remove_all(folder);

  EXPECT_FALSE(this->viewer->helpShown());
  this->press("h", 'h');
  EXPECT_TRUE(this->viewer->helpShown());
  EXPECT_TRUE(this->changed());
}
