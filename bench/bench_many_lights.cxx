// Frame times of the lab8 scene (data/scenes/lab8.json, its directional light kept) under 1 to
// 256 point lights spread over it, tile-culled and unculled (LABLIGHT_LIGHT_CULLING=off) in
// alternate pairs of frames (the first of each builds the grid); 1280x720 on EGL, medians of
// 5 frames each, markers hidden. The lights are the Ogre3D table's shortest row (range 7) or,
// with --lamps, small lamps (Kq 2000) that culling can skip. Machine-readable:
//   env -u DISPLAY build/bin/bench_many_lights [--lamps] --benchmark_format=json
#include "LabBackend.h"
#include "LabFrameTimer.h"
#include "LabScene.h"
#include "LabSceneBuilder.h"
#include "LabShading.h"

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

namespace
{
constexpr int frames = 5;
bool lamps = false;

// n point lights at random places over the ground, random colours, seeded.
std::vector<lablight::LightParameters> pointLights(int n)
{
  std::mt19937 random(14);
  const auto uniform = [&random](double low, double high) { return low + (high - low) * (random() / 4294967296.0); };
  const lablight::Attenuation attenuation =
    lamps ? lablight::Attenuation{ 1, 0, 2000 } : lablight::Attenuation{ 1, 0.7, 1.8 };
  std::vector<lablight::LightParameters> lights;
  for (int i = 0; i < n; ++i)
  {
    const lablight::Vec3 position{ uniform(-10, 10), uniform(0.1, 1.5), uniform(-10, 6) };
    const lablight::Vec3 colour{ uniform(0.2, 1), uniform(0.2, 1), uniform(0.2, 1) };
    lights.push_back(lablight::pointLight(position, attenuation, colour, 0.05, 0.5));
  }
  return lights;
}

void ManyPointLights(benchmark::State& state)
{
  const int n = int(state.range(0));
  auto window = lablight::startRenderWindow(lablight::Backend::EGL, false).window;
  window->SetSize(1280, 720);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  lablight::Scene scene = lablight::loadScene(LABLIGHT_SOURCE_DIR "/data/scenes/lab8.json");
  std::vector<lablight::LightParameters> lights{ scene.lights->front() };
  for (const lablight::LightParameters& light : pointLights(n))
  {
    lights.push_back(light);
  }
  scene.lights = lights;
  const lablight::BuiltScene built = lablight::buildScene(scene, renderer, lablight::quietImport());
  lablight::placeCamera(scene.camera, renderer);
  lablight::applyLabShading(renderer, lablight::ShadingModel::BlinnPhong);
  for (vtkActor* marker : built.markers)
  {
    if (marker)
    {
      marker->SetVisibility(false);
    }
  }
  std::vector<double> culled;
  std::vector<double> unculled;
  for (auto _ : state)
  {
    for (int frame = -1; frame < frames; ++frame) // one frame each to compile and warm up
    {
      // After each switch an untimed frame builds the light grid: the timed one is a frame
      // of a still view (a camera move rebuilds it: README, Many lights).
      setenv("LABLIGHT_LIGHT_CULLING", "tiles", 1);
      labbench::frameMs(window);
      const double culledMs = labbench::frameMs(window);
      setenv("LABLIGHT_LIGHT_CULLING", "off", 1);
      labbench::frameMs(window);
      const double unculledMs = labbench::frameMs(window);
      if (frame >= 0)
      {
        culled.push_back(culledMs);
        unculled.push_back(unculledMs);
      }
    }
  }
  unsetenv("LABLIGHT_LIGHT_CULLING");
  state.counters["lights"] = n;
  state.counters["culled_ms"] = labbench::median(culled);
  state.counters["unculled_ms"] = labbench::median(unculled);
  window->RemoveRenderer(renderer);
}
BENCHMARK(ManyPointLights)->RangeMultiplier(2)->Range(1, 256)->Iterations(1)->Unit(benchmark::kMillisecond);
}

int main(int argc, char** argv)
{
  for (int i = 1; i < argc; ++i)
  {
    lamps = lamps || std::strcmp(argv[i], "--lamps") == 0;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
