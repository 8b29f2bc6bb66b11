// What the lab's shadows cost on the lab8 scene (data/scenes/lab8.json, 1280x720, EGL, markers
// hidden), side by side in one process: a still frame with no shadows, with the directional
// light's, with a point light's (the maps reused, as a still view draws them), a frame that
// draws the maps again (a light moved), a 36-step camera orbit with and without shadows, and
// the still frame against 1 to 8 shadowed lights (lab8's three and five more point lights).
// Each pair is measured in turn, medians of 5. Machine-readable:
//   env -u DISPLAY build/bin/bench_shadows --benchmark_format=json
#include "LabBackend.h"
#include "LabFrameTimer.h"
#include "LabLights.h"
#include "LabScene.h"
#include "LabSceneBuilder.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLightCollection.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

namespace
{
int frames()
{
  return labbench::smoke() ? 1 : 5;
}

// lab8 with its lights and five more point lights over the crates, none casting shadows yet.
struct Lab8
{
  vtkSmartPointer<vtkRenderWindow> window = lablight::startRenderWindow(lablight::Backend::EGL, false).window;
  vtkNew<vtkRenderer> renderer;
  std::vector<vtkLabLight*> lights;

  explicit Lab8(int extraLights)
  {
    this->window->SetSize(labbench::smoke() ? 320 : 1280, labbench::smoke() ? 180 : 720);
    this->window->AddRenderer(this->renderer);
    lablight::Scene scene = lablight::loadScene(LABLIGHT_SOURCE_DIR "/data/scenes/lab8.json");
    for (int i = 0; i < extraLights; ++i)
    {
      scene.lights->push_back(
        lablight::pointLight({ -8.0 + 4 * i, 2.5, -3.0 + 2 * (i % 2) }, { 1, 0.14, 0.07 }, { 0.3, 0.3, 0.3 }, 0.02));
    }
    const lablight::BuiltScene built = lablight::buildScene(scene, this->renderer, lablight::quietImport());
    lablight::placeCamera(scene.camera, this->renderer);
    for (vtkActor* marker : built.markers)
    {
      if (marker)
      {
        marker->SetVisibility(false);
      }
    }
    for (const auto& light : built.lights)
    {
      this->lights.push_back(vtkLabLight::SafeDownCast(light));
    }
  }

  // The first `n` lights cast shadows (the directional light is lab8's first).
  void shadows(int n, int skip = 0)
  {
    for (size_t i = 0; i < this->lights.size(); ++i)
    {
      this->lights[i]->SetShadows(int(i) >= skip && int(i) < skip + n);
    }
    labbench::frameMs(this->window); // compiles, draws the maps
    labbench::frameMs(this->window);
  }

  double still() { return labbench::frameMs(this->window); }

  double orbit()
  {
    const auto start = std::chrono::steady_clock::now();
    for (int step = 0; step < (labbench::smoke() ? 2 : 36); ++step)
    {
      this->renderer->GetActiveCamera()->Azimuth(10);
      labbench::frameMs(this->window);
    }
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
};

// Still frames with no shadows, the directional light's and a point light's, and a frame
// that draws the maps again; then an orbit with the directional light's shadows and without.
void ShadowedFrames(benchmark::State& state)
{
  Lab8 lab8(0);
  std::vector<double> none, directional, point, redraw, orbitPlain, orbitShadowed;
  for (auto _ : state)
  {
    for (int round = 0; round < frames(); ++round)
    {
      lab8.shadows(0);
      none.push_back(lab8.still());
      orbitPlain.push_back(lab8.orbit());
      lab8.shadows(1);
      directional.push_back(lab8.still());
      orbitShadowed.push_back(lab8.orbit());
      double p[3];
      lab8.lights[0]->GetPosition(p);
      lab8.lights[0]->SetPosition(p[0] * 1.001, p[1], p[2]); // the maps drawn again
      redraw.push_back(lab8.still());
      lab8.lights[0]->SetPosition(p);
      lab8.shadows(1, 1); // lab8's first point light
      point.push_back(lab8.still());
    }
  }
  state.counters["none_ms"] = labbench::median(none);
  state.counters["directional_ms"] = labbench::median(directional);
  state.counters["point_ms"] = labbench::median(point);
  state.counters["redraw_ms"] = labbench::median(redraw);
  state.counters["orbit_ms"] = labbench::median(orbitPlain);
  state.counters["orbit_shadowed_ms"] = labbench::median(orbitShadowed);
  state.counters["directional_over_none"] = labbench::median(directional) / labbench::median(none);
  state.counters["point_over_none"] = labbench::median(point) / labbench::median(none);
  state.counters["orbit_over_plain"] = labbench::median(orbitShadowed) / labbench::median(orbitPlain);
}
BENCHMARK(ShadowedFrames)->Iterations(1)->Unit(benchmark::kMillisecond);

// The still frame against how many lights cast shadows (0 to 8), lab8's three lights and five
// more point lights always on.
void ShadowedLights(benchmark::State& state)
{
  const int n = int(state.range(0));
  Lab8 lab8(5);
  std::vector<double> without, with;
  for (auto _ : state)
  {
    for (int round = 0; round < frames(); ++round)
    {
      lab8.shadows(0);
      without.push_back(lab8.still());
      lab8.shadows(n);
      with.push_back(lab8.still());
    }
  }
  state.counters["shadowed"] = n;
  state.counters["none_ms"] = labbench::median(without);
  state.counters["shadowed_ms"] = labbench::median(with);
}
BENCHMARK(ShadowedLights)->DenseRange(1, 8)->Iterations(1)->Unit(benchmark::kMillisecond);
}

BENCHMARK_MAIN();
