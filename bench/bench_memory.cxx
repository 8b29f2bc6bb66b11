// No growth: renders FRAMES frames of a scene in one process (EGL, DISPLAY unset, a small
// window) and imports a model IMPORTS times, rendering each import once, printing the
// resident set size (VmRSS) along the way and how much it grew after the warm-up.
//   env -u DISPLAY build/bin/bench_memory [FRAMES [IMPORTS [SCENE [MODEL]]]]
// Defaults: 5000 frames of data/scenes/lab-specular-maps.json (three models, both maps; lab8
// is ten times slower a frame on llvmpipe) at 320x180, 500 imports of data/models/crate.obj
// (with its diffuse and specular maps). Not a test: read the figures.
#include "LabBackend.h"
#include "LabScene.h"
#include "LabSceneBuilder.h"
#include "LabShading.h"
#include "LabShadingModel.h"
#include "vtkLabOBJImporter.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace
{
// VmRSS of this process, in KiB.
long residentKiB()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  long value = 0;
  while (status >> key)
  {
    if (key == "VmRSS:")
    {
      status >> value;
      return value;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

double mib(long kib)
{
  return kib / 1024.0;
}

struct Growth
{
  const char* what;
  long baseline = 0; // after the warm-up
  long peak = 0;

  void report(long done, long total, long warmUp)
  {
    const long now = residentKiB();
    peak = std::max(peak, now);
    if (done == warmUp)
    {
      baseline = now;
    }
    const std::string growth =
      done < warmUp ? "(warming up)" : "growth since warm-up " + std::to_string(now - baseline) + " KiB";
    std::printf("%s %6ld/%ld  rss %7.1f MiB  %s\n", what, done, total, mib(now), growth.c_str());
    std::fflush(stdout);
  }
};
}

int main(int argc, char* argv[])
{
  const long frames = argc > 1 ? std::atol(argv[1]) : 5000;
  const long imports = argc > 2 ? std::atol(argv[2]) : 500;
  const std::string scenePath = argc > 3 ? argv[3] : LABLIGHT_SOURCE_DIR "/data/scenes/lab-specular-maps.json";
  const std::string modelPath = argc > 4 ? argv[4] : LABLIGHT_SOURCE_DIR "/data/models/crate.obj";

  lablight::RenderWindowStart start = lablight::startRenderWindow(lablight::Backend::EGL, false);
  if (!start.window)
  {
    std::fprintf(stderr, "bench_memory: egl: %s\n", start.error.c_str());
    return 3;
  }
  vtkRenderWindow* window = start.window;
  window->SetSize(320, 180);
  std::printf("bench_memory: start, rss %.1f MiB\n", mib(residentKiB()));

  const auto began = std::chrono::steady_clock::now();
  {
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    const lablight::Scene scene = lablight::loadScene(scenePath);
    const lablight::BuiltScene built = lablight::buildScene(scene, renderer, lablight::quietImport());
    lablight::placeCamera(scene.camera, renderer);
    lablight::applyLabShading(renderer, scene.shading.value_or(lablight::ShadingModel::BlinnPhong));
    Growth growth{ "frame " };
    const long warmUp = std::min(frames, 100L);
    for (long frame = 1; frame <= frames; ++frame)
    {
      renderer->GetActiveCamera()->Azimuth(0.5); // every frame a new view: the camera lights move
      window->Render();
      if (frame == warmUp || frame % 500 == 0 || frame == frames)
      {
        growth.report(frame, frames, warmUp);
      }
    }
    std::printf("frames: %ld in %.1f s, growth %ld KiB after frame %ld, peak %.1f MiB\n", frames,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(), residentKiB() - growth.baseline,
      warmUp, mib(growth.peak));
    window->RemoveRenderer(renderer);
  }

  const auto importsBegan = std::chrono::steady_clock::now();
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  Growth growth{ "import" };
  const long warmUp = std::min(imports, 10L);
  for (long import = 1; import <= imports; ++import)
  {
    vtkNew<vtkLabOBJImporter> importer;
    importer->SetFileName(modelPath.c_str());
    importer->SetRenderWindow(window);
    importer->Update();
    if (!importer->GetErrorMessage().empty())
    {
      std::fprintf(stderr, "bench_memory: %s\n", importer->GetErrorMessage().c_str());
      return 1;
    }
    lablight::applyLabShading(renderer, lablight::ShadingModel::BlinnPhong);
    renderer->ResetCamera();
    window->Render(); // its textures and buffers reach the GPU side too
    renderer->RemoveAllViewProps();
    if (import == warmUp || import % 50 == 0 || import == imports)
    {
      growth.report(import, imports, warmUp);
    }
  }
  std::printf("imports: %ld in %.1f s, growth %ld KiB after import %ld, peak %.1f MiB\n", imports,
    std::chrono::duration<double>(std::chrono::steady_clock::now() - importsBegan).count(),
    residentKiB() - growth.baseline, warmUp, mib(growth.peak));
  return 0;
}
