// Frame time against copies: a scatter of data/models/crate.obj (its diffuse and specular maps)
// of 1 to 100,000 copies (bench/scatter.sh's spread layout) at 1280x720 on EGL, drawn as
// instances and as one actor per copy (to 10,000; 100,000 actors take minutes to build).
// "build" is the scene's building, once; the time per iteration is one frame, GPU included,
// with lablight's default FXAA.
//   env -u DISPLAY build/bin/bench_scatter --benchmark_format=json > scatter.json
// Whole-process times: bench/scatter.sh.
#include "LabAntiAliasing.h"
#include "LabBackend.h"
#include "LabFrameTimer.h"
#include "LabScene.h"
#include "LabSceneBuilder.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <utility>

namespace
{
// bench/scatter.sh's "spread" layout: one copy per 4 square units, the camera and box growing
// with the count, under lab8.json's lights.
lablight::Scene scatter(int copies)
{
  lablight::Scene scene;
  lablight::ScatterSpec spec;
  spec.model = LABLIGHT_SOURCE_DIR "/data/models/crate.obj";
  spec.count = copies;
  spec.seed = 8;
  const double half = std::max(5.0, std::sqrt(double(copies)));
  spec.min = { -half, 0, -half };
  spec.max = { half, 0, half };
  scene.scatters.push_back(spec);
  scene.camera.position = lablight::Vec3{ 0, 0.75 * half, 1.7 * half };
  scene.camera.focalPoint = lablight::Vec3{ 0, 0.5, 0 };
  scene.camera.viewAngle = 30;
  scene.lights.emplace();
  lablight::LightParameters sun;
  sun.direction = { -0.4, -1.0, -0.5 };
  sun.colour = { 0.35, 0.38, 0.5 };
  sun.ambient = 0.15;
  sun.specular = 0.3;
  scene.lights->push_back(sun);
  for (const auto& [position, colour] :
    { std::pair<lablight::Vec3, lablight::Vec3>{ { -3.5, 1.6, 1.5 }, { 1, 0.7, 0.4 } },
      std::pair<lablight::Vec3, lablight::Vec3>{ { 4, 1.2, -2.5 }, { 0.45, 0.7, 1 } } })
  {
    lablight::LightParameters lamp;
    lamp.type = lablight::LightParameters::Type::Point;
    lamp.position = position;
    lamp.colour = colour;
    lamp.range = 32;
    lamp.ambient = 0.1;
    lamp.specular = 1;
    scene.lights->push_back(lamp);
  }
  return scene;
}

void frame(benchmark::State& state, lablight::Copies copies)
{
  lablight::RenderWindowStart start = lablight::startRenderWindow(lablight::Backend::EGL, false);
  if (!start.window)
  {
    state.SkipWithError(start.error.c_str());
    return;
  }
  start.window->SetSize(1280, 720);
  vtkNew<vtkRenderer> renderer;
  start.window->AddRenderer(renderer);
  lablight::setAntiAliasing(start.window, lablight::AntiAliasing::FXAA); // lablight's default, no MSAA
  const auto begin = std::chrono::steady_clock::now();
  lablight::buildScene(scatter(static_cast<int>(state.range(0))), renderer, lablight::quietImport(), {}, true, copies);
  const double first = labbench::frameMs(start.window); // uploads and shader builds
  state.counters["build_ms"] =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  state.counters["first_frame_ms"] = first;
  for (auto _ : state)
  {
    state.SetIterationTime(labbench::frameMs(start.window) / 1000.0);
  }
  state.counters["copies"] = static_cast<double>(state.range(0));
}

void instanced(benchmark::State& state)
{
  frame(state, lablight::Copies::Instanced);
}

void actors(benchmark::State& state)
{
  frame(state, lablight::Copies::Actors);
}
}

BENCHMARK(instanced)
  ->RangeMultiplier(10)
  ->Range(1, 100000)
  ->UseManualTime()
  ->Unit(benchmark::kMillisecond)
  ->Iterations(5);
BENCHMARK(actors)->RangeMultiplier(10)->Range(1, 10000)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_MAIN();
