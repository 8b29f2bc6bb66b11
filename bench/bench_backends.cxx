// Frame time of one 1280x720 render on the backend named by LABLIGHT_BENCH_BACKEND;
// bench/backends.sh runs it once per backend. A frame is Render() until the GPU is done.
#include "LabBackend.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

namespace
{
void frame(benchmark::State& state)
{
  const char* name = std::getenv("LABLIGHT_BENCH_BACKEND");
  const auto backend = lablight::parseBackend(name ? name : "egl");
  lablight::RenderWindowStart start = lablight::startRenderWindow(*backend, false);
  if (!start.window)
  {
    state.SkipWithError(start.error.c_str());
    return;
  }
  start.window->SetSize(1280, 720);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  start.window->AddRenderer(renderer);
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(start.window);
  window->Render(); // the first frame compiles shaders: not timed
  window->WaitForCompletion();
  for (auto _ : state)
  {
    renderer->GetActiveCamera()->Azimuth(1); // a new view each frame
    window->Render();
    window->WaitForCompletion();
  }
  state.SetLabel(lablight::backendName(start.backend));
}
}

BENCHMARK(frame)->Iterations(1)->Repetitions(20)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
