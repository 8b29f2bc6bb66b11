// The viewer's frames while the camera moves and once it stops, on an X window (Xvfb):
// the mouse orbits the camera through the interactor's events and its own event loop
// draws the still frame.
#include "LabAntiAliasing.h"
#include "LabInteractiveFrames.h"
#include "LabProcess.h"
#include "LabSceneBuilder.h"
#include "LabShading.h"
#include "LabTestSupport.h"
#include "LabViewerWindow.h"
#include "vtkLabInstancedMapper.h"
#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkActor2DCollection.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkObjectFactory.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <thread>

#include <vtkXRenderWindowInteractor.h> // after gtest: X11 defines None

namespace fs = std::filesystem;

// VTK's X interactor, with the timers its event loop fires.
class vtkLabTestInteractor : public vtkXRenderWindowInteractor
{
public:
  static vtkLabTestInteractor* New();
  vtkTypeMacro(vtkLabTestInteractor, vtkXRenderWindowInteractor);
  void fireTimers() { this->FireTimers(); }
};
vtkStandardNewMacro(vtkLabTestInteractor);

namespace
{
constexpr int width = 320;
constexpr int height = 180;

// What one frame of the scene's renderer was: its size in pixels and the mappers drawn.
struct Drawn
{
  int size[2] = { 0, 0 };
  double factor = 1;
  bool decimated = false;
};

class InteractiveFrames : public ::testing::Test
{
protected:
  // VTK 9.3's X interactor keeps each initialized one in a static list that its destructor
  // leaves it in, so the next test's event loop read the freed one (a segfault on trixie):
  // its own loop ends first, which takes it off the list.
  void TearDown() override
  {
    if (this->interactor->GetInitialized())
    {
      this->interactor->TerminateApp();
      this->interactor->ProcessEvents();
    }
  }

  // The viewer as lablight opens it (main.cxx), with `settings`.
  void open(const std::string& scenePath, lablight::InteractionSettings settings)
  {
    lablight::RenderWindowStart start = lablight::startRenderWindow(lablight::Backend::X, true);
    ASSERT_TRUE(start.window) << start.error;
    this->window = start.window;
    this->window->SetSize(width, height);
    this->renderer->SetBackground(0.05, 0.05, 0.08);
    this->window->AddRenderer(this->renderer);
    lablight::setAntiAliasing(this->window, lablight::AntiAliasing::FXAA);
    const lablight::Scene scene = lablight::loadScene(labtest::sourcePath(scenePath));
    this->built = lablight::buildScene(scene, this->renderer, lablight::quietImport());
    this->addToScene();
    this->opened =
      std::make_unique<lablight::LabViewerWindow>(this->renderer, this->built, scene.camera, this->interactor, settings);
    this->viewer = &this->opened->viewer();
    this->frames = &this->opened->frames();
    this->watch->SetClientData(this);
    this->watch->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*)
      {
        auto* test = static_cast<InteractiveFrames*>(self);
        Drawn drawn;
        drawn.size[0] = test->renderer->GetSize()[0];
        drawn.size[1] = test->renderer->GetSize()[1];
        drawn.factor = test->frames->lastFactor();
        drawn.decimated = test->frames->lastDecimated();
        test->drawn.push_back(drawn);
      });
    this->renderer->AddObserver(vtkCommand::EndEvent, this->watch);
    this->window->Render();
    this->runEventLoop(100); // the new window's expose events, and their frames
  }

  virtual void addToScene() {}

  void mouse(unsigned long event, int x, int y)
  {
    this->interactor->SetEventInformation(x, y);
    this->interactor->InvokeEvent(event);
  }

  // Drags the left button across the window: VTK's trackball turns the camera.
  void orbit(int steps)
  {
    this->mouse(vtkCommand::LeftButtonPressEvent, width / 2, height / 2);
    for (int i = 1; i <= steps; ++i)
    {
      this->mouse(vtkCommand::MouseMoveEvent, width / 2 + 4 * i, height / 2 + i);
    }
    this->mouse(vtkCommand::LeftButtonReleaseEvent, width / 2 + 4 * steps, height / 2 + steps);
  }

  // The interactor's events and timers for `ms`, as its event loop handles them (which
  // cannot be left and entered again: leaving it finalizes the window).
  void runEventLoop(int ms)
  {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < end)
    {
      this->interactor->ProcessEvents();
      this->interactor->fireTimers();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

  vtkSmartPointer<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkLabTestInteractor> interactor;
  lablight::BuiltScene built;
  std::unique_ptr<lablight::LabViewerWindow> opened;
  lablight::LabViewer* viewer = nullptr;
  lablight::LabInteractiveFrames* frames = nullptr;
  vtkNew<vtkCallbackCommand> watch;
  std::vector<Drawn> drawn;
};

// A budget no frame meets: every moving frame at the most reduction.
lablight::InteractionSettings tightBudget()
{
  lablight::InteractionSettings settings;
  settings.frameBudgetMs = 0.01;
  return settings;
}

std::string exact(double value)
{
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

std::string vec(const double* v)
{
  return exact(v[0]) + "," + exact(v[1]) + "," + exact(v[2]);
}

// Mean luminance of each block x block square.
std::vector<double> blockMeans(const labtest::Image& image, int block)
{
  std::vector<double> means;
  for (int by = 0; by + block <= image.height; by += block)
  {
    for (int bx = 0; bx + block <= image.width; bx += block)
    {
      double sum = 0;
      for (int y = by; y < by + block; ++y)
      {
        for (int x = bx; x < bx + block; ++x)
        {
          const std::uint8_t* p = image.at(x, y);
          sum += 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
        }
      }
      means.push_back(sum / (block * block));
    }
  }
  return means;
}
}

TEST_F(InteractiveFrames, TheStillFrameAfterAnOrbitIsTheOutputsByteForByte)
{
  this->open("data/scenes/lab8.json", tightBudget());
  this->drawn.clear();
  this->orbit(12);
  ASSERT_GE(this->drawn.size(), 12u);
  for (const Drawn& frame : this->drawn)
  {
    EXPECT_GT(frame.factor, 1) << "every frame of the orbit is reduced";
  }
  EXPECT_TRUE(this->frames->moving());
  const size_t moving = this->drawn.size();
  this->runEventLoop(lablight::LabInteractiveFrames::stillDelayMs + 350);
  EXPECT_FALSE(this->frames->moving()) << "the still frame came within the loop's time";
  ASSERT_EQ(this->drawn.size(), moving + 1) << "one still frame";
  EXPECT_EQ(this->drawn.back().factor, 1);
  EXPECT_EQ(this->drawn.back().size[0], width);
  EXPECT_EQ(this->drawn.back().size[1], height);

  const labtest::Image still = labtest::grab(this->window);
  vtkCamera* camera = this->renderer->GetActiveCamera();
  const fs::path output = fs::temp_directory_path() / "lablight-interactive-still.png";
  const labtest::Run run = labtest::runLablight({ labtest::sourcePath("data/scenes/lab8.json"), "--resolution",
    std::to_string(width) + "," + std::to_string(height), "--camera-position", vec(camera->GetPosition()),
    "--camera-focal-point", vec(camera->GetFocalPoint()), "--camera-view-up", vec(camera->GetViewUp()),
    "--camera-view-angle", exact(camera->GetViewAngle()), "--backend", "x", "--output", output.string() });
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const labtest::Image rendered = labtest::readPng(output.string());
  fs::remove(output);
  ASSERT_EQ(rendered.width, still.width);
  ASSERT_EQ(rendered.height, still.height);

  // The scene's picture under the legend is --output's whole; the frame drawn, with the
  // legend, is --output's everywhere but in the legend's rectangle. (On the window's backend:
  // --output on EGL differs from X in a few pixels of lab8, 11 of 57,600 at this size.)
  this->viewer->overlay()->DrawOff();
  const labtest::Image bare = labtest::grab(this->window);
  this->viewer->overlay()->DrawOn();
  EXPECT_EQ(labtest::maxChannelDifference(bare, rendered), 0) << "the scene under the legend";
  int right = -1;
  int top = height;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      if (std::memcmp(still.at(x, y), bare.at(x, y), 3) != 0)
      {
        right = std::max(right, x);
        top = std::min(top, y);
      }
    }
  }
  ASSERT_GT(right, 50) << "the legend drawn";
  size_t compared = 0;
  size_t differing = 0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      if (x <= right && y >= top)
      {
        continue;
      }
      ++compared;
      differing += std::memcmp(still.at(x, y), rendered.at(x, y), 3) != 0;
    }
  }
  EXPECT_GT(compared, size_t(width * height / 2)) << "the legend covers at most half";
  EXPECT_EQ(differing, 0u) << "of " << compared << " pixels; both in tests/out/interactive-still*.png";
  if (differing)
  {
    fs::create_directories(labtest::binaryPath("tests/out"));
    labtest::writePng(still, labtest::binaryPath("tests/out/interactive-still.png"));
    labtest::writePng(rendered, labtest::binaryPath("tests/out/interactive-still-output.png"));
  }
}

TEST_F(InteractiveFrames, ReducedFramesAreDrawnAtTheReducedSizeAndFillTheWindow)
{
  this->open("data/scenes/lab8.json", tightBudget());
  const labtest::Image before = labtest::grab(this->window);
  // A new view, so that a picture left from the last frame cannot pass for the stretched one.
  this->renderer->GetActiveCamera()->Azimuth(35);
  this->renderer->ResetCameraClippingRange();
  this->drawn.clear();
  this->frames->moved();
  const labtest::Image reduced = labtest::grab(this->window);
  ASSERT_EQ(this->drawn.size(), 1u);
  const Drawn frame = this->drawn.front();
  EXPECT_EQ(frame.factor, 8) << "a budget no frame meets: the most reduction";
  EXPECT_EQ(frame.size[0], 40) << "320 / 8";
  EXPECT_EQ(frame.size[1], 23) << "180 / 8, rounded";
  EXPECT_EQ(this->renderer->GetSize()[0], width) << "the full viewport again between frames, for the mouse";
  this->frames->stillNow();
  const labtest::Image full = labtest::grab(this->window);
  EXPECT_GT(labtest::maxChannelDifference(full, reduced), 40) << "a coarser picture";
  // Stretched over the whole window: the means of 40-pixel blocks as the full frame's of the
  // same view (the picture left from the last frame, not stretched over, differs in 6 of 32).
  const auto blocksOff = [](const labtest::Image& a, const labtest::Image& b)
  {
    const std::vector<double> ma = blockMeans(a, 40);
    const std::vector<double> mb = blockMeans(b, 40);
    size_t off = 0;
    for (size_t i = 0; i < ma.size(); ++i)
    {
      off += std::abs(ma[i] - mb[i]) > 12;
    }
    return double(off) / ma.size();
  };
  EXPECT_GT(blocksOff(before, full), 0.12) << "the new view differs from the last";
  EXPECT_LT(blocksOff(reduced, full), 0.05);
}

TEST_F(InteractiveFrames, ImageReductionOffDrawsMovingFramesAtTheFullSize)
{
  lablight::InteractionSettings settings = tightBudget();
  settings.imageReduction = false;
  this->open("data/scenes/lab8.json", settings);
  this->drawn.clear();
  this->orbit(3);
  ASSERT_FALSE(this->drawn.empty());
  for (const Drawn& frame : this->drawn)
  {
    EXPECT_EQ(frame.factor, 1);
    EXPECT_EQ(frame.size[0], width);
  }
}

// lab8 and a sphere of 320,000 triangles, above the copies' threshold.
class InteractiveFramesLargeMesh : public InteractiveFrames
{
protected:
  void addToScene() override
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(400);
    sphere->SetPhiResolution(400);
    sphere->SetRadius(1.5);
    sphere->SetCenter(0, 2, 0);
    vtkNew<vtkLabPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    this->large->SetMapper(mapper);
    this->renderer->AddActor(this->large);
  }
  vtkNew<vtkActor> large;
};

TEST_F(InteractiveFramesLargeMesh, TheDecimatedCopyIsDrawnOnlyWhileMoving)
{
  this->open("data/scenes/lab8.json", lablight::InteractionSettings{});
  lablight::LabDecimatedCopies& copies = this->frames->copies();
  ASSERT_EQ(copies.count(), 1u) << "the sphere alone is above the threshold";
  vtkMapper* full = this->large->GetMapper();
  for (int wait = 0; wait < 600 && !copies.ready(); ++wait)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(copies.ready());
  const vtkIdType triangles = vtkPolyData::SafeDownCast(full->GetInputDataObject(0, 0))->GetNumberOfPolys();
  const vtkIdType copied = copies.copyMapper(0)->GetInput()->GetNumberOfPolys();
  EXPECT_GT(copied, 1000);
  EXPECT_LT(copied, triangles / 4) << "of " << triangles;

  std::vector<vtkMapper*> drawnWith;
  vtkNew<vtkCallbackCommand> which;
  struct Context
  {
    vtkActor* actor;
    std::vector<vtkMapper*>* mappers;
  } context{ this->large, &drawnWith };
  which->SetClientData(&context);
  which->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*)
    {
      auto* c = static_cast<Context*>(client);
      c->mappers->push_back(c->actor->GetMapper());
    });
  this->renderer->AddObserver(vtkCommand::EndEvent, which);
  this->orbit(4);
  ASSERT_FALSE(drawnWith.empty());
  for (vtkMapper* mapper : drawnWith)
  {
    EXPECT_EQ(mapper, copies.copyMapper(0)) << "the copy while moving";
  }
  drawnWith.clear();
  this->runEventLoop(lablight::LabInteractiveFrames::stillDelayMs + 350);
  ASSERT_EQ(drawnWith.size(), 1u);
  EXPECT_EQ(drawnWith.front(), full) << "the full mesh once still";
  EXPECT_EQ(this->large->GetMapper(), full);
}

TEST_F(InteractiveFrames, ZShowsTheFrameRateAndHidesItAgain)
{
  this->open("data/scenes/lab8.json", lablight::InteractionSettings{});
  const labtest::Image before = labtest::grab(this->window);
  EXPECT_EQ(this->viewer->legend().find("fps"), std::string::npos);
  this->interactor->SetKeyEventInformation(0, 0, 'z', 1, "z");
  this->interactor->InvokeEvent(vtkCommand::KeyPressEvent);
  this->interactor->InvokeEvent(vtkCommand::CharEvent);
  EXPECT_TRUE(this->viewer->frameRateShown());
  labtest::grab(this->window);
  const std::string legend = this->viewer->legend();
  const size_t at = legend.find(" fps");
  ASSERT_NE(at, std::string::npos) << legend;
  const double rate = std::stod(legend.substr(legend.rfind('\n', at) + 1));
  EXPECT_NEAR(rate, this->viewer->framesPerSecond(), 0.05);
  EXPECT_GT(rate, 0.1);
  EXPECT_GT(labtest::fractionDifferent(before, labtest::grab(this->window), 0), 0) << "the legend's new line";
  this->interactor->InvokeEvent(vtkCommand::KeyPressEvent);
  this->interactor->InvokeEvent(vtkCommand::CharEvent);
  EXPECT_FALSE(this->viewer->frameRateShown());
  EXPECT_EQ(this->viewer->legend().find("fps"), std::string::npos);
}

TEST(DecimatedCopies, LargeMeshesGetOneAndInstancedOnesKeepTheirPlacements)
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkSphereSource> sphere; // 2 x 400 x 398 triangles
  sphere->SetThetaResolution(400);
  sphere->SetPhiResolution(400);
  vtkNew<vtkSphereSource> small;
  vtkNew<vtkLabPolyDataMapper> large;
  large->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkLabPolyDataMapper> light;
  light->SetInputConnection(small->GetOutputPort());
  vtkNew<vtkLabInstancedMapper> instanced;
  instanced->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkMatrix4x4> placement;
  instanced->AddInstance(placement);
  placement->SetElement(0, 3, 4);
  instanced->AddInstance(placement);
  for (vtkMapper* mapper : { static_cast<vtkMapper*>(large), static_cast<vtkMapper*>(light),
         static_cast<vtkMapper*>(instanced) })
  {
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
  }
  lablight::LabDecimatedCopies copies(renderer);
  ASSERT_EQ(copies.count(), 2u) << "the large sphere, plain and instanced";
  EXPECT_EQ(copies.actor(0)->GetMapper(), large.Get());
  while (!copies.ready())
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_FALSE(vtkLabInstancedMapper::SafeDownCast(copies.copyMapper(0)));
  auto* instancedCopy = vtkLabInstancedMapper::SafeDownCast(copies.copyMapper(1));
  ASSERT_TRUE(instancedCopy) << "drawn at each placement, as the full mesh";
  ASSERT_EQ(instancedCopy->GetNumberOfInstances(), 2);
  vtkNew<vtkMatrix4x4> second;
  instancedCopy->GetInstance(1, second);
  EXPECT_EQ(second->GetElement(0, 3), 4);
  EXPECT_EQ(lablight::LabDecimatedCopies(renderer, 10).count(), 3u) << "the small sphere too, above 10 triangles";
}
