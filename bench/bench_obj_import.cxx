// Import time and peak memory of vtkLabOBJImporter against VTK's vtkOBJImporter on OBJ
// files (make_bench_obj.py; import_curve.sh runs the curve), alternating in one run.
// Each import runs in a child process, so that its peak resident memory (wait4's
// ru_maxrss) is its own; an empty child gives the memory every child starts with.
#include "vtkLabOBJImporter.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkOBJImporter.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
/// What a child found: the import's seconds (-1: it failed) and CPU seconds (all its
/// threads: a figure that load from other jobs changes less), the triangles and the
/// textured actors it made, and (from the parent) the child's peak RSS in MiB.
struct Measured
{
  double seconds = -1;
  double cpuSeconds = 0;
  long triangles = 0;
  long texturedActors = 0;
  double peakMiB = 0;
};

enum class Importer
{
  Ours,
  Vtk,
  None // an empty child: the baseline of the peaks
};

const char* nameOf(Importer importer)
{
  return importer == Importer::Ours ? "vtkLabOBJImporter" : importer == Importer::Vtk ? "vtkOBJImporter" : "none";
}

double processCpuSeconds()
{
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

template <typename T>
Measured importOnce(const std::string& model)
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<T> importer;
  importer->SetFileName(model.c_str());
  if constexpr (std::is_same_v<T, vtkOBJImporter>)
  {
    // It does not read mtllib: it is told the MTL and the texture folder.
    const std::string mtl = fs::path(model).replace_extension(".mtl").string();
    importer->SetFileNameMTL(mtl.c_str());
    importer->SetTexturePath(fs::path(model).parent_path().c_str());
  }
  vtkNew<vtkRenderWindow> window; // never rendered: the importers only add actors
  window->AddRenderer(renderer);
  importer->SetRenderWindow(window);
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = processCpuSeconds();
  importer->Update();
  Measured measured;
  measured.cpuSeconds = processCpuSeconds() - cpuStart;
  measured.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
  {
    if (auto* mesh = vtkPolyData::SafeDownCast(actor->GetMapper() ? actor->GetMapper()->GetInput() : nullptr))
    {
      measured.triangles += mesh->GetNumberOfPolys();
    }
    measured.texturedActors += actor->GetTexture() != nullptr;
  }
  if (measured.triangles == 0)
  {
    measured.seconds = -1;
  }
  return measured;
}

Measured inChild(Importer importer, const std::string& model)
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
    Measured measured;
    measured.seconds = 0;
    if (importer != Importer::None)
    {
      measured = importer == Importer::Ours ? importOnce<vtkLabOBJImporter>(model) : importOnce<vtkOBJImporter>(model);
    }
    (void)!write(pipeFds[1], &measured, sizeof measured);
    _exit(0); // skips freeing everything: teardown is not part of the import
  }
  close(pipeFds[1]);
  Measured measured;
  if (read(pipeFds[0], &measured, sizeof measured) != sizeof measured)
  {
    measured = Measured();
  }
  close(pipeFds[0]);
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  measured.peakMiB = usage.ru_maxrss / 1024.0; // KiB on Linux
  return measured;
}

double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n == 0 ? 0 : n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

int usage()
{
  std::cerr << "usage: bench_obj_import [--runs N] [--csv FILE] [--runs-csv FILE] FILE.obj...\n"
               "  (python3 bench/make_bench_obj.py FILE.obj [SIDE]; bench/import_curve.sh runs the curve)\n";
  return 2;
}
}

int main(int argc, char** argv)
{
  int runs = 5;
  std::string summaryCsv;
  std::string runsCsv;
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if ((arg == "--runs" || arg == "--csv" || arg == "--runs-csv") && i + 1 < argc)
    {
      const std::string value = argv[++i];
      if (arg == "--runs")
      {
        runs = std::max(1, std::atoi(value.c_str()));
      }
      else
      {
        (arg == "--csv" ? summaryCsv : runsCsv) = value;
      }
    }
    else if (!arg.empty() && arg[0] != '-')
    {
      models.push_back(arg);
    }
    else
    {
      return usage();
    }
  }
  if (models.empty())
  {
    return usage();
  }
  std::ofstream summary;
  std::ofstream everyRun;
  if (!summaryCsv.empty())
  {
    summary.open(summaryCsv);
    summary << "file,bytes,triangles,importer,runs,median_s,min_s,max_s,median_cpu_s,median_peak_mib,baseline_mib\n";
  }
  if (!runsCsv.empty())
  {
    everyRun.open(runsCsv);
    everyRun << "file,bytes,importer,run,seconds,cpu_s,peak_mib,triangles,textured_actors\n";
  }
  const double baseline = inChild(Importer::None, "").peakMiB;
  std::cout << "every child starts at " << std::fixed << std::setprecision(1) << baseline << " MiB (an empty child)\n";
  std::cout << "file                        bytes   triangles  vtkLabOBJImporter (CPU)        vtkOBJImporter (CPU)       "
               "ratio (CPU)\n";
  bool failed = false;
  for (const std::string& model : models)
  {
    const auto bytes = static_cast<long long>(fs::file_size(model));
    std::vector<Measured> measured[2];
    for (int run = 1; run <= runs; ++run) // alternating, so that drift hits both alike
    {
      for (const Importer importer : { Importer::Ours, Importer::Vtk })
      {
        const Measured m = inChild(importer, model);
        measured[importer == Importer::Vtk].push_back(m);
        if (everyRun.is_open())
        {
          everyRun << model << "," << bytes << "," << nameOf(importer) << "," << run << "," << m.seconds << ","
                   << m.cpuSeconds << "," << m.peakMiB << "," << m.triangles << "," << m.texturedActors << "\n";
        }
        if (m.seconds < 0 || m.triangles != measured[0].front().triangles)
        {
          std::cerr << model << ": " << nameOf(importer) << " failed, or its triangles differ (" << m.triangles
                    << ")\n";
          failed = true;
        }
      }
    }
    double medians[2];
    double cpu[2];
    double peaks[2];
    for (int k = 0; k < 2; ++k)
    {
      std::vector<double> seconds;
      std::vector<double> cpuSeconds;
      std::vector<double> peak;
      for (const Measured& m : measured[k])
      {
        seconds.push_back(m.seconds);
        cpuSeconds.push_back(m.cpuSeconds);
        peak.push_back(m.peakMiB);
      }
      medians[k] = median(seconds);
      cpu[k] = median(cpuSeconds);
      peaks[k] = median(peak);
      if (summary.is_open())
      {
        summary << model << "," << bytes << "," << measured[0].front().triangles << ","
                << nameOf(k ? Importer::Vtk : Importer::Ours) << "," << runs << "," << medians[k] << ","
                << *std::min_element(seconds.begin(), seconds.end()) << ","
                << *std::max_element(seconds.begin(), seconds.end()) << "," << cpu[k] << "," << peaks[k] << "," << baseline << "\n";
      }
    }
    std::cout << std::left << std::setw(22) << fs::path(model).filename().string() << std::right << std::setw(11)
              << bytes << std::setw(12) << measured[0].front().triangles;
    for (int k = 0; k < 2; ++k)
    {
      std::cout << std::setprecision(3) << std::setw(8) << medians[k] << " s (" << std::setw(6) << cpu[k] << ") "
                << std::setprecision(1) << std::setw(6) << peaks[k] << " MiB";
    }
    std::cout << std::setprecision(2) << std::setw(7) << medians[1] / medians[0] << "x (" << cpu[1] / cpu[0] << "x)\n";
  }
  std::cout << "(medians of " << runs << " alternating runs; peaks are each child's whole peak RSS)\n";
  return failed ? 1 : 0;
}
