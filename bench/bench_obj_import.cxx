// Import time and peak memory of vtkLabOBJImporter against VTK's vtkOBJImporter on one
// OBJ file (make_bench_obj.py), alternating. Each import runs in a child process, so
// that its peak resident memory (wait4's ru_maxrss) is its own.
#include "vtkLabOBJImporter.h"

#include <vtkNew.h>
#include <vtkOBJImporter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>

namespace
{
std::string model;

/// Seconds the import took in a child process, and that child's peak RSS in MiB.
struct Measured
{
  double seconds = -1;
  double peakMiB = 0;
};

template <typename Importer>
double importOnce()
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<Importer> importer;
  importer->SetFileName(model.c_str());
  if constexpr (std::is_same_v<Importer, vtkOBJImporter>)
  {
    // It does not read mtllib: it is told the MTL and the texture folder.
    const std::string mtl = std::filesystem::path(model).replace_extension(".mtl").string();
    importer->SetFileNameMTL(mtl.c_str());
    importer->SetTexturePath(std::filesystem::path(model).parent_path().c_str());
  }
  vtkNew<vtkRenderWindow> window; // never rendered: the importers only add actors
  window->AddRenderer(renderer);
  importer->SetRenderWindow(window);
  const auto start = std::chrono::steady_clock::now();
  importer->Update();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return renderer->GetActors()->GetNumberOfItems() > 0 ? seconds : -1;
}

template <typename Importer>
Measured inChild()
{
  int pipeFds[2];
  if (pipe(pipeFds) != 0)
  {
    return {};
  }
  const pid_t child = fork();
  if (child == 0)
  {
    close(pipeFds[0]);
    const double seconds = importOnce<Importer>();
    (void)!write(pipeFds[1], &seconds, sizeof seconds);
    _exit(0); // skips freeing everything: teardown is not part of the import
  }
  close(pipeFds[1]);
  Measured measured;
  if (read(pipeFds[0], &measured.seconds, sizeof measured.seconds) != sizeof measured.seconds)
  {
    measured.seconds = -1;
  }
  close(pipeFds[0]);
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  measured.peakMiB = usage.ru_maxrss / 1024.0; // KiB on Linux
  return measured;
}

template <typename Importer>
void importBenchmark(benchmark::State& state)
{
  for (auto _ : state)
  {
    const Measured measured = inChild<Importer>();
    if (measured.seconds < 0)
    {
      state.SkipWithError("the import failed or added no actor");
      return;
    }
    state.SetIterationTime(measured.seconds);
    state.counters["peak_MiB"] = measured.peakMiB;
  }
}
}

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  if (argc != 2)
  {
    std::cerr << "usage: bench_obj_import [benchmark options] FILE.obj (python3 bench/make_bench_obj.py FILE.obj)\n";
    return 2;
  }
  model = argv[1];
  for (int round = 1; round <= 3; ++round) // alternating, so that drift hits both alike
  {
    const std::string suffix = "/round:" + std::to_string(round);
    benchmark::RegisterBenchmark(("vtkLabOBJImporter" + suffix).c_str(), importBenchmark<vtkLabOBJImporter>)
      ->UseManualTime()
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("vtkOBJImporter" + suffix).c_str(), importBenchmark<vtkOBJImporter>)
      ->UseManualTime()
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
