// Frame times of the lab shading: against VTK's own shading of the same textured model
// under the same lights (one directional, two point lights), frames alternating between
// the two, and for 1 to 32 point lights. 1280x720 on EGL; medians of 25 frames.
#include "LabBackend.h"
#include "LabFrameTimer.h"
#include "LabLights.h"
#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkTexturedSphereSource.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace
{
constexpr int frames = 25;

struct Bench
{
  vtkSmartPointer<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTexturedSphereSource> model;
  vtkNew<vtkTexture> texture;

  Bench()
  {
    window = lablight::startRenderWindow(lablight::Backend::EGL, false).window;
    window->SetSize(1280, 720);
    window->AddRenderer(renderer);
    model->SetThetaResolution(256);
    model->SetPhiResolution(128);
    vtkNew<vtkImageData> checker;
    checker->SetDimensions(256, 256, 1);
    checker->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    auto* p = static_cast<unsigned char*>(checker->GetScalarPointer());
    for (int i = 0; i < 256 * 256; ++i, p += 3)
    {
      const bool odd = ((i % 256) / 32 + (i / 256) / 32) % 2;
      p[0] = odd ? 230 : 60;
      p[1] = odd ? 120 : 70;
      p[2] = odd ? 30 : 90;
    }
    texture->SetInputData(checker);
    texture->InterpolateOn();
  }

  vtkSmartPointer<vtkActor> addActor(vtkPolyDataMapper* mapper)
  {
    mapper->SetInputConnection(model->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->SetTexture(texture);
    actor->GetProperty()->SetSpecular(1.0);
    actor->GetProperty()->SetSpecularPower(32);
    renderer->AddActor(actor);
    renderer->ResetCamera();
    return actor;
  }

  double frameMs() { return labbench::frameMs(window); }
};

using labbench::median;

void addPointLights(vtkRenderer* renderer, int count)
{
  for (int i = 0; i < count; ++i)
  {
    const double angle = 2 * M_PI * i / count;
    renderer->AddLight(lablight::makePointLight({ 1.5 * std::cos(angle), 1.5 * std::sin(angle), 1.0 },
      lablight::attenuationForRange(20).preset.attenuation, { 0.6, 0.6, 0.6 }));
  }
}

void LabAgainstVtk(benchmark::State& state)
{
  Bench bench;
  vtkNew<vtkLabPolyDataMapper> labMapper;
  vtkNew<vtkPolyDataMapper> vtkMapper;
  auto lab = bench.addActor(labMapper);
  auto vtk = bench.addActor(vtkMapper);
  bench.renderer->AddLight(lablight::makeDirectionalLight({ -0.3, -0.5, -1.0 }));
  addPointLights(bench.renderer, 2);
  std::vector<double> labMs;
  std::vector<double> vtkMs;
  for (auto _ : state)
  {
    for (int frame = -2; frame < frames; ++frame) // two frames each to compile and warm up
    {
      lab->SetVisibility(true);
      vtk->SetVisibility(false);
      const double labFrame = bench.frameMs();
      lab->SetVisibility(false);
      vtk->SetVisibility(true);
      const double vtkFrame = bench.frameMs();
      if (frame >= 0)
      {
        labMs.push_back(labFrame);
        vtkMs.push_back(vtkFrame);
      }
    }
  }
  state.counters["lab_ms"] = median(labMs);
  state.counters["vtk_ms"] = median(vtkMs);
  state.counters["lab_over_vtk"] = median(labMs) / median(vtkMs);
}
BENCHMARK(LabAgainstVtk)->Iterations(1)->Unit(benchmark::kMillisecond);

void LabPointLights(benchmark::State& state)
{
  Bench bench;
  vtkNew<vtkLabPolyDataMapper> mapper;
  bench.addActor(mapper);
  addPointLights(bench.renderer, static_cast<int>(state.range(0)));
  std::vector<double> ms;
  for (auto _ : state)
  {
    for (int frame = -2; frame < frames; ++frame)
    {
      const double frameMs = bench.frameMs();
      if (frame >= 0)
      {
        ms.push_back(frameMs);
      }
    }
  }
  state.counters["frame_ms"] = median(ms);
}
BENCHMARK(LabPointLights)->RangeMultiplier(2)->Range(1, 32)->Iterations(1)->Unit(benchmark::kMillisecond);
}

BENCHMARK_MAIN();
