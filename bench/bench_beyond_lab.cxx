// The cost of the terms beyond the lab: a textured sphere on a floor under 1 directional
// and 2 point lights (the base), then with 2 spot lights, with their shadows, and with each
// anti-aliasing mode. 1280x720 on EGL, one window per variant, frames taken in turn across
// the variants; medians of 15 frames, and each variant's ratio to the base.
#include "LabAntiAliasing.h"
#include "LabBackend.h"
#include "LabFrameTimer.h"
#include "LabLights.h"
#include "LabShading.h"

#include <vtkActor.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexturedSphereSource.h>

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace
{
constexpr int frames = 15;

struct Variant
{
  std::string name;
  int spots = 0;
  bool shadows = false;
  lablight::AntiAliasing antiAliasing = lablight::AntiAliasing::None;
};

vtkSmartPointer<vtkRenderWindow> sceneWindow(const Variant& variant)
{
  auto window = lablight::startRenderWindow(lablight::Backend::EGL, false).window;
  window->SetSize(1280, 720);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(256);
  sphere->SetPhiResolution(128);
  vtkNew<vtkCubeSource> floor;
  floor->SetBounds(-4, 4, -1.2, -1, -4, 4);
  for (vtkAlgorithm* source : { static_cast<vtkAlgorithm*>(sphere), static_cast<vtkAlgorithm*>(floor) })
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(source->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetSpecular(1.0);
    actor->GetProperty()->SetSpecularPower(32);
    renderer->AddActor(actor);
  }
  lablight::LightParameters sun = lablight::directionalLight({ -0.3, -1, -0.4 }, { 0.5, 0.5, 0.5 });
  sun.shadows = variant.shadows;
  renderer->AddLight(lablight::makeLight(sun));
  for (double x : { -1.5, 1.5 })
  {
    renderer->AddLight(lablight::makePointLight({ x, 1, 1.5 }, lablight::attenuationForRange(20).preset.attenuation));
  }
  for (int i = 0; i < variant.spots; ++i)
  {
    lablight::LightParameters spot = lablight::spotLight({ i ? 2.0 : -2.0, 3, 1 }, { i ? -0.5 : 0.5, -1, -0.3 }, 12.5,
      17.5, lablight::attenuationForRange(50).preset.attenuation);
    spot.shadows = variant.shadows;
    renderer->AddLight(lablight::makeLight(spot));
  }
  lablight::applyLabShading(renderer);
  lablight::setShadows(renderer, variant.shadows);
  lablight::setAntiAliasing(window, variant.antiAliasing);
  renderer->ResetCamera();
  return window;
}

void BeyondTheLab(benchmark::State& state)
{
  using lablight::AntiAliasing;
  const std::vector<Variant> variants = { { "base" }, { "spots", 2 }, { "spots_shadows", 2, true },
    { "spots_fxaa", 2, false, AntiAliasing::FXAA }, { "spots_msaa", 2, false, AntiAliasing::MSAA } };
  std::vector<vtkSmartPointer<vtkRenderWindow>> windows;
  for (const Variant& variant : variants)
  {
    windows.push_back(sceneWindow(variant));
  }
  std::vector<std::vector<double>> ms(variants.size());
  for (auto _ : state)
  {
    for (int frame = -2; frame < frames; ++frame) // two frames each to compile and warm up
    {
      for (size_t v = 0; v < variants.size(); ++v)
      {
        const double t = labbench::frameMs(windows[v]);
        if (frame >= 0)
        {
          ms[v].push_back(t);
        }
      }
    }
  }
  const double base = labbench::median(ms[0]);
  for (size_t v = 0; v < variants.size(); ++v)
  {
    state.counters[variants[v].name + "_ms"] = labbench::median(ms[v]);
    state.counters[variants[v].name + "_over_base"] = labbench::median(ms[v]) / base;
  }
}
BENCHMARK(BeyondTheLab)->Iterations(1)->Unit(benchmark::kMillisecond);
}

BENCHMARK_MAIN();
