// lablight: meshes and scenes under the lab's lighting, in a window or straight to a PNG.
#include "LabAntiAliasing.h"
#include "LabBackend.h"
#include "LabBatch.h"
#include "LabBatchWorker.h"
#include "LabError.h"
#include "LabHugePageMalloc.h"
#include "LabExitCode.h"
#include "LabImageFile.h"
#include "LabOSMesa.h"
#include "LabOptions.h"
#include "LabReference.h"
#include "LabRender.h"
#include "LabSceneBuilder.h"
#include "LabSnapshot.h"
#include "LabViewerWindow.h"
#include "LabWindowCache.h"
#include "vtkLabOutputWindow.h"

#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <unistd.h>

#ifdef __SANITIZE_ADDRESS__
#include <sanitizer/lsan_interface.h>
#endif

using namespace lablight;

namespace
{
// The lab8 demo scene: installed beside the program, else in the source tree it was built from.
std::string demoScene()
{
  std::error_code error;
  const auto program = std::filesystem::read_symlink("/proc/self/exe", error);
  const auto installed = program.parent_path().parent_path() / "share/lablight/scenes/lab8.json";
  return std::filesystem::exists(installed, error) ? installed.string()
                                                   : std::string(LABLIGHT_DATA_DIR "/scenes/lab8.json");
}

Scene sceneOf(const Options& options)
{
  Scene scene = sceneFromFiles(options.files.empty() ? std::vector<std::string>{ demoScene() } : options.files);
  Scene given;
  given.camera = options.camera;
  given.background = options.background;
  given.shading = options.shading;
  given.colorSpace = options.colorSpace;
  given.antiAliasing = options.antiAliasing;
  given.shadowResolution = options.shadowResolution;
  given.shadowKernel = options.shadowKernel;
  given.interaction = options.interaction;
  if (!options.lights.empty())
  {
    given.lights = options.lights;
  }
  overlaySettings(scene, given);
  for (ObjectSpec& object : scene.objects)
  {
    overlayLook(object.look, options.look);
  }
  scene.shadowsForAll = options.shadows;
  return scene;
}

// Shows "loading 12/48" on a terminal once loading has taken half a second.
Progress loadProgress(bool quiet)
{
  if (quiet || !isatty(STDERR_FILENO))
  {
    return {};
  }
  const auto start = std::chrono::steady_clock::now();
  return [start, last = start](size_t placed, size_t total) mutable
  {
    const auto now = std::chrono::steady_clock::now();
    const bool late = now - start >= std::chrono::milliseconds(500);
    const bool done = placed == total;
    // Once it is late, a line every tenth of a second, and the last one.
    if (late && (done || now - last >= std::chrono::milliseconds(100)))
    {
      last = now;
      std::fprintf(stderr, "\rlablight: loading %zu/%zu models%s", placed, total, done ? "\n" : "");
    }
  };
}

// Ends a render to a file once its PNG is written and closed, its lines printed: the
// scene, the window, its GL context and LLVM's compiled shaders are not torn down (40 ms of
// 0.7 s on Stellarium's Sterngarten). The sanitizers' leak check still runs first.
[[noreturn]] void endWritten(int code)
{
#ifdef __SANITIZE_ADDRESS__
  __lsan_do_leak_check();
#endif
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

// Throws Error with the line of an output that cannot be written.
void written(const std::string& why)
{
  if (!why.empty())
  {
    throw Error(exitcode::badInput, why);
  }
}

// Compares the image with the baseline; returns the exit code, or throws Error. On a
// mismatch the image is written (to `render`, unless it is there already) and its heat map
// beside it.
int compareAndReport(vtkImageData* image, const Options& options, const std::string& render, bool renderWritten)
{
  const ReferenceComparison comparison = compareWithReference(image, options.reference, options.referenceSettings);
  if (comparison.baselineMissing)
  {
    written(writePngFile(options.reference, image));
    throw Error(exitcode::referenceMismatch,
      options.reference + ": no baseline; the render was written there: look at it, and keep it if it is right");
  }
  if (comparison.unreadable)
  {
    throw Error(exitcode::badInput, comparison.problem);
  }
  if (!comparison.problem.empty())
  {
    throw Error(exitcode::referenceMismatch, options.reference + ": " + comparison.problem);
  }
  if (!options.quiet)
  {
    std::cout << "reference error " << comparison.error << " (threshold " << options.referenceSettings.threshold
              << "): " << (comparison.matches ? "match" : "MISMATCH") << "\n";
  }
  if (comparison.matches)
  {
    return exitcode::done;
  }
  const std::string difference = std::filesystem::path(render).replace_extension(".diff.png").string();
  if (!renderWritten)
  {
    written(writePngFile(render, image));
  }
  written(writePngFile(difference, comparison.difference));
  throw Error(exitcode::referenceMismatch,
    options.reference + ": the render differs (error " + std::to_string(comparison.error) + "); wrote " +
      (render == options.compare ? difference : render + " and " + difference));
}

// Writes the render, compares it with the baseline when asked; returns the exit code, or
// throws Error.
int writeAndCompare(vtkRenderWindow* window, const Options& options, PngOutput& output)
{
  vtkSmartPointer<vtkImageData> image = snapshot(window);
  if (!options.output.empty())
  {
    written(output.write(image));
  }
  if (options.reference.empty())
  {
    return exitcode::done;
  }
  const std::string render = options.output.empty()
    ? std::filesystem::path(options.reference).replace_extension(".render.png").string()
    : options.output;
  return compareAndReport(image, options, render, !options.output.empty());
}

// --compare PNG: the image read, not rendered, compared as a render would be.
int compareFile(const Options& options)
{
  if (std::string why = fileProblem(options.compare); !why.empty())
  {
    throw Error(exitcode::badInput, why);
  }
  const DecodedImage decoded = sniffImageFormat(options.compare) == ImageFormat::Png
    ? decodePng(options.compare, maximumOutputPixels)
    : DecodedImage{ nullptr, "not a PNG that can be read" };
  if (!decoded.image)
  {
    throw Error(exitcode::badInput,
      options.compare + ": " +
        (decoded.tooLarge ? "larger than " + std::to_string(maximumOutputPixels) + " pixels" : decoded.problem));
  }
  return compareAndReport(decoded.image, options, options.compare, true);
}
}

int serveBatch(const Options& options, char** argv);

// lablight itself; every error is thrown as Error and printed by main. A batch worker
// passes the windows it keeps between cases.
int run(int argc, char** argv, WindowCache* windows = nullptr)
{
  Options options;
  if (auto stop = parseOptions(argc, argv, options))
  {
    return *stop;
  }
  vtkLabOutputWindow::Install(options.verbose);
  if (!options.compare.empty())
  {
    return compareFile(options);
  }
  if (!options.batch.empty())
  {
    std::error_code error;
    const std::string self = std::filesystem::read_symlink("/proc/self/exe", error).string();
    return runBatch(options.batch,
      { self.empty() ? argv[0] : self, options.report, options.jobs, options.updateBaselines,
        backendName(options.backend), options.quiet, options.processPerCase });
  }
  if (options.batchWorker && !windows)
  {
    return serveBatch(options, argv);
  }
  const bool onScreen = options.output.empty() && options.reference.empty();
  if (onScreen && !(options.backend == Backend::Auto || options.backend == Backend::X))
  {
    throw Error(
      exitcode::badUsage, std::string("--backend ") + backendName(options.backend) + " is headless: give --output");
  }
  if (onScreen && !displayReachable())
  {
    throw Error(exitcode::badUsage, "no display to open a window on: give --output PNG");
  }
  const Scene scene = sceneOf(options);
  if (!windows && modelBytes(scene) >= hugePagesInputBytes)
  {
    restartOnHugePages(argv);
  }

  const AntiAliasing antiAliasing = scene.antiAliasing.value_or(AntiAliasing::FXAA);
  RenderWindowStart start =
    windows ? windows->acquire(options.backend, antiAliasing) : startRenderWindow(options.backend, onScreen);
  if (start.needsOSMesaPreload && windows)
  {
    throw Error(exitcode::backendFailure, "osmesa: a case of another backend's batch worker");
  }
  if (start.needsOSMesaPreload)
  {
    const std::string why = restartWithOSMesa(argv); // returns only on failure
    throw Error(exitcode::backendFailure, std::string("osmesa: ") + why);
  }
  if (!start.window)
  {
    throw Error(exitcode::backendFailure, std::string(backendName(start.backend)) + ": " + start.error);
  }
  // Reserved only now: the OSMesa restart above would leave a temporary file behind.
  PngOutput output(options.output);
  if (!options.output.empty())
  {
    written(output.reserve());
  }
  vtkRenderWindow* window = start.window;
  window->SetSize(options.width, options.height);
  window->SetWindowName("LabLight");
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.05, 0.05, 0.08);
  window->AddRenderer(renderer);
  setAntiAliasing(window, antiAliasing);
  BuiltScene built =
    buildScene(scene, renderer, { !options.quiet, options.verbose, options.maxTexturePixels, options.textureRoot },
      loadProgress(options.quiet), !options.noMaps);
  if (!onScreen)
  {
    const int code = writeAndCompare(window, options, output);
    if (code == exitcode::done && options.verbose)
    {
      std::cerr << "lablight: rendered on " << backendName(start.backend) << "\n";
    }
    if (!windows)
    {
      endWritten(code);
    }
    return code;
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  LabViewerWindow viewer(renderer, std::move(built), scene.camera, interactor, interactionSettings(scene.interaction));
  window->Render();
  interactor->Start();
  return exitcode::done;
}

// lablight --batch-worker --backend B: the cases of a batch, one after another, in the
// backend's windows; OSMesa is preloaded before the first case is read.
int serveBatch(const Options& options, char** argv)
{
  WindowCache windows;
  if (windows.acquire(options.backend, AntiAliasing::FXAA).needsOSMesaPreload)
  {
    const std::string why = restartWithOSMesa(argv); // returns only on failure
    throw Error(exitcode::backendFailure, std::string("osmesa: ") + why);
  }
  return serveCases(
    [&](const std::vector<std::string>& arguments)
    {
      std::vector<char*> words{ argv[0] };
      for (const std::string& word : arguments)
      {
        words.push_back(const_cast<char*>(word.c_str()));
      }
      words.push_back(nullptr);
      int code = exitcode::done;
      try
      {
        code = run(static_cast<int>(words.size() - 1), words.data(), &windows);
      }
      catch (const Error& e)
      {
        std::cerr << "lablight: " << e.what() << "\n";
        code = e.code;
      }
      windows.clear();
      return code;
    });
}

int main(int argc, char** argv)
{
  try
  {
    return run(argc, argv);
  }
  catch (const Error& e)
  {
    std::cerr << "lablight: " << e.what() << "\n";
    return e.code;
  }
}
