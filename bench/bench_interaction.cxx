// The viewer's frames through an orbit: the same 100 mouse positions of a left-button drag
// sent to the viewer's interactor (vtkLabInteractorStyle, LabInteractiveFrames) on an X
// window (run under Xvfb; --backend egl: a headless window), each step's time from the
// mouse event to its frame done (GPU included), median and 95th percentile. Three scenes,
// lab8, lab8 under 64 small lamps and a model (the 4M-triangle grid of make_bench_obj.py);
// each orbit drawn reduced (the viewer's defaults) and full (every reduction off, the frames
// before #25), alternating, in one process. 1280x720; an untimed orbit of 10 steps warms
// each mode up, and the still frame comes between orbits.
//   xvfb-run -a build/bin/bench_interaction --csv interaction.csv --model build/bench/data/obj/grid1415.obj
// LABLIGHT_BENCH_SMOKE=1: 320x180, 10 steps.
#include "LabAntiAliasing.h"
#include "LabBackend.h"
#include "LabFrameTimer.h"
#include "LabScene.h"
#include "LabSceneBuilder.h"
#include "LabViewerWindow.h"

#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace
{
struct Times
{
  std::vector<double> ms;
  std::vector<double> factors; // each step's image reduction factor
};

double percentile(std::vector<double> values, double p)
{
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(p * values.size()));
  return values[std::max<size_t>(rank, 1) - 1];
}

// 64 lamps of Kq 2000 (each lights a circle about 0.5 across) in an 8 x 8 grid over lab8's ground.
std::vector<lablight::LightParameters> lamps()
{
  std::vector<lablight::LightParameters> grid;
  for (int i = 0; i < 64; ++i)
  {
    const lablight::Vec3 at{ -9 + 18 * (i % 8) / 7.0, 0.4, -9 + 14 * (i / 8) / 7.0 };
    const lablight::Vec3 colour{ 0.4 + 0.6 * ((i * 37) % 11) / 10.0, 0.6, 0.4 + 0.6 * ((i * 17) % 7) / 6.0 };
    grid.push_back(lablight::pointLight(at, { 1, 0, 2000 }, colour, 0.05, 0.5));
  }
  return grid;
}

class Orbit
{
public:
  Orbit(lablight::Backend backend, int width, int height, const lablight::Scene& scene)
    : Width(width)
    , Height(height)
  {
    this->Window = lablight::startRenderWindow(backend, backend == lablight::Backend::X).window;
    if (!this->Window)
    {
      throw std::runtime_error(std::string(lablight::backendName(backend)) + " did not start");
    }
    this->Window->SetSize(width, height);
    // A headless window has no X events: the events are sent, not read.
    this->Interactor = backend == lablight::Backend::X
      ? vtkSmartPointer<vtkRenderWindowInteractor>::New()
      : vtkSmartPointer<vtkRenderWindowInteractor>(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New());
    this->Renderer->SetBackground(0.05, 0.05, 0.08);
    this->Window->AddRenderer(this->Renderer);
    lablight::setAntiAliasing(this->Window, scene.antiAliasing.value_or(lablight::AntiAliasing::FXAA));
    this->Built = lablight::buildScene(scene, this->Renderer, lablight::quietImport());
    this->Opened = std::make_unique<lablight::LabViewerWindow>(
      this->Renderer, this->Built, scene.camera, this->Interactor, lablight::InteractionSettings{});
    this->Frames = &this->Opened->frames();
    const auto start = std::chrono::steady_clock::now();
    while (!this->Frames->copies().ready()) // made in the background while the user looks
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    this->CopiesMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    this->Window->Render();
  }

  // `steps` positions of the drag, each timed; reduced or with every reduction off.
  Times drag(int steps, bool reduced)
  {
    this->Opened->style()->SetFrames(reduced ? this->Frames : nullptr);
    Times times;
    this->mouse(vtkCommand::LeftButtonPressEvent, 0);
    for (int i = 1; i <= steps; ++i)
    {
      const auto start = std::chrono::steady_clock::now();
      this->mouse(vtkCommand::MouseMoveEvent, i); // the frames wait for the frame's end, in both modes
      times.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      times.factors.push_back(this->Frames->lastFactor());
    }
    this->mouse(vtkCommand::LeftButtonReleaseEvent, steps);
    this->Frames->stillNow(); // what the timer draws 150 ms later
    return times;
  }

  double copiesMs() const { return this->CopiesMs; }
  size_t copies() const { return this->Frames->copies().count(); }

private:
  // Step i of the orbit: 6 pixels right a step, up and down along a sine.
  void mouse(unsigned long event, int i)
  {
    const int x = this->Width / 4 + (i * 6 * this->Width) / 1280;
    const int y = this->Height / 2 + static_cast<int>(std::lround(40.0 * this->Height / 720 * std::sin(i / 16.0)));
    this->Interactor->SetEventInformation(x, y);
    this->Interactor->InvokeEvent(event);
  }

  int Width;
  int Height;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
  lablight::BuiltScene Built;
  std::unique_ptr<lablight::LabViewerWindow> Opened;
  lablight::LabInteractiveFrames* Frames = nullptr;
  double CopiesMs = 0;
};
}

int main(int argc, char** argv)
{
  std::string csv = "interaction.csv";
  std::string model;
  lablight::Backend backend = lablight::Backend::X;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string option = argv[i];
    if (option == "--csv")
    {
      csv = argv[i + 1];
    }
    else if (option == "--model")
    {
      model = argv[i + 1];
    }
    else if (option == "--backend" && lablight::parseBackend(argv[i + 1]))
    {
      backend = *lablight::parseBackend(argv[i + 1]);
    }
    else
    {
      std::cerr << "usage: bench_interaction [--csv FILE] [--model OBJ] [--backend x|egl]\n";
      return 2;
    }
  }
  const bool smoke = labbench::smoke();
  const int width = smoke ? 320 : 1280;
  const int height = smoke ? 180 : 720;
  const int steps = smoke ? 10 : 100;

  std::vector<std::pair<std::string, lablight::Scene>> scenes;
  const std::string lab8 = LABLIGHT_SOURCE_DIR "/data/scenes/lab8.json";
  scenes.emplace_back("lab8", lablight::loadScene(lab8));
  lablight::Scene lit = lablight::loadScene(lab8);
  for (const lablight::LightParameters& lamp : lamps())
  {
    lit.lights->push_back(lamp);
  }
  scenes.emplace_back("lab8-64-lamps", lit);
  if (!model.empty())
  {
    scenes.emplace_back("model-" + std::filesystem::path(model).stem().string(), lablight::sceneFromFiles({ model }));
  }

  std::ofstream out(csv);
  out << "scene,mode,median_ms,p95_ms\n";
  // Every step beside it: interaction-steps.csv for interaction.csv.
  const std::filesystem::path stepsPath =
    std::filesystem::path(csv).replace_filename(std::filesystem::path(csv).stem().string() + "-steps.csv");
  std::ofstream stepsOut(stepsPath);
  stepsOut << "scene,mode,step,ms,factor\n";
  for (const auto& [name, scene] : scenes)
  {
    Orbit orbit(backend, width, height, scene);
    orbit.drag(10, true); // warm-ups: shaders compiled, the copies uploaded
    orbit.drag(10, false);
    const Times reduced = orbit.drag(steps, true);
    const Times full = orbit.drag(steps, false);
    for (const auto& [mode, times] : { std::pair{ "reduced", &reduced }, std::pair{ "full", &full } })
    {
      out << name << "," << mode << "," << labbench::median(times->ms) << "," << percentile(times->ms, 0.95) << "\n";
      for (size_t i = 0; i < times->ms.size(); ++i)
      {
        stepsOut << name << "," << mode << "," << i + 1 << "," << times->ms[i] << "," << times->factors[i] << "\n";
      }
    }
    std::cout << name << ": reduced median " << labbench::median(reduced.ms) << " ms, p95 "
              << percentile(reduced.ms, 0.95) << " ms (median factor " << labbench::median(reduced.factors)
              << "); full median "
              << labbench::median(full.ms) << " ms, p95 " << percentile(full.ms, 0.95) << " ms; ratio "
              << labbench::median(reduced.ms) / labbench::median(full.ms) << "; " << orbit.copies()
              << " decimated copies, ready " << orbit.copiesMs() << " ms after the viewer opened\n";
  }
  return 0;
}
