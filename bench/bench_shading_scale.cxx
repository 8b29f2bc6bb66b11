// The lab shading against VTK's own as a scene grows: frame times of the same textured
// sphere under the same lights (one directional, two point lights), frames alternating
// between the two, at 1280x720 and 1920x1080, and against the sphere's triangles (10k to
// 4M) at 1280x720. On EGL; medians of 25 frames (3 and small sizes with
// LABLIGHT_BENCH_SMOKE=1).
#include "LabBackend.h"
#include "LabFrameTimer.h"
#include "LabLights.h"
#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexturedSphereSource.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace
{
// The medians of alternating frames of the lab's mapper and VTK's, on a sphere of about
// `triangles` triangles filling a window of this size.
void alternate(benchmark::State& state, int width, int height, int triangles)
{
  const int frames = labbench::smoke() ? 3 : 25;
  vtkSmartPointer<vtkRenderWindow> window = lablight::startRenderWindow(lablight::Backend::EGL, false).window;
  if (!window)
  {
    state.SkipWithError("EGL cannot start");
    return;
  }
  window->SetSize(width, height);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkTexturedSphereSource> sphere; // 2 x theta x (phi - 1) triangles
  const int phi = std::max(4, int(std::sqrt(triangles / 4.0)));
  sphere->SetPhiResolution(phi);
  sphere->SetThetaResolution(std::max(4, triangles / (2 * (phi - 1))));
  vtkNew<vtkLabPolyDataMapper> labMapper;
  vtkNew<vtkPolyDataMapper> vtkMapper;
  std::vector<vtkSmartPointer<vtkActor>> actors;
  for (vtkPolyDataMapper* mapper : { static_cast<vtkPolyDataMapper*>(labMapper), static_cast<vtkPolyDataMapper*>(vtkMapper) })
  {
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetSpecular(1.0);
    actor->GetProperty()->SetSpecularPower(32);
    renderer->AddActor(actor);
    actors.push_back(actor);
  }
  renderer->ResetCamera();
  renderer->AddLight(lablight::makeDirectionalLight({ -0.3, -0.5, -1.0 }));
  for (double x : { -1.5, 1.5 })
  {
    renderer->AddLight(lablight::makePointLight({ x, 0.5, 1.0 }, lablight::attenuationForRange(20).preset.attenuation));
  }
  std::vector<double> ms[2];
  for (auto _ : state)
  {
    for (int frame = -2; frame < frames; ++frame) // two frames each to compile and warm up
    {
      for (int which = 0; which < 2; ++which)
      {
        actors[which]->SetVisibility(true);
        actors[1 - which]->SetVisibility(false);
        const double took = labbench::frameMs(window);
        if (frame >= 0)
        {
          ms[which].push_back(took);
        }
      }
    }
  }
  state.counters["triangles"] = double(2 * sphere->GetThetaResolution() * (phi - 1));
  state.counters["lab_ms"] = labbench::median(ms[0]);
  state.counters["vtk_ms"] = labbench::median(ms[1]);
  state.counters["lab_over_vtk"] = labbench::median(ms[0]) / labbench::median(ms[1]);
}

void ShadingAtResolution(benchmark::State& state)
{
  alternate(state, int(state.range(0)), int(state.range(1)), labbench::smoke() ? 10000 : 131072);
}
BENCHMARK(ShadingAtResolution)->Args({ 1280, 720 })->Args({ 1920, 1080 })->Iterations(1)->Unit(benchmark::kMillisecond);

void ShadingAgainstTriangles(benchmark::State& state)
{
  alternate(state, 1280, 720, int(state.range(0)));
}
BENCHMARK(ShadingAgainstTriangles)
  ->Apply(
    [](benchmark::internal::Benchmark* b)
    {
      for (int triangles : labbench::smoke() ? std::vector<int>{ 10000 } : std::vector<int>{ 10000, 100000, 1000000, 4000000 })
      {
        b->Arg(triangles);
      }
    })
  ->Iterations(1)
  ->Unit(benchmark::kMillisecond);
}

BENCHMARK_MAIN();
