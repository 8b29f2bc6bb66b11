// lablight: shows OBJ models under the lab's lighting, in a window or straight to a PNG.
#include "LabBackend.h"
#include "LabExitCode.h"
#include "LabLights.h"
#include "LabOSMesa.h"
#include "LabOptions.h"
#include "LabRender.h"
#include "LabShading.h"

#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <iostream>

using namespace lablight;

namespace
{
int fail(int code, const std::string& line)
{
  std::cerr << "lablight: " << line << "\n";
  return code;
}
}

int main(int argc, char** argv)
{
  Options options;
  if (auto stop = parseOptions(argc, argv, options))
  {
    return *stop;
  }
  const bool onScreen = options.output.empty();
  if (onScreen && !(options.backend == Backend::Auto || options.backend == Backend::X))
  {
    return fail(exitcode::badUsage,
      std::string("--backend ") + backendName(options.backend) + " is headless: give --output");
  }
  if (onScreen && !displayReachable())
  {
    return fail(exitcode::badUsage, "no display to open a window on: give --output PNG");
  }
  if (options.files.empty())
  {
    return fail(exitcode::badUsage, "no model given (see --help)");
  }

  RenderWindowStart start = startRenderWindow(options.backend, onScreen);
  if (start.needsOSMesaPreload)
  {
    const std::string why = restartWithOSMesa(argv); // returns only on failure
    return fail(exitcode::backendFailure, std::string("osmesa: ") + why);
  }
  if (!start.window)
  {
    return fail(exitcode::backendFailure, std::string(backendName(start.backend)) + ": " + start.error);
  }
  // Reserved only now: the OSMesa restart above would leave a temporary file behind.
  PngOutput output(options.output);
  if (!onScreen)
  {
    if (std::string why = output.reserve(); !why.empty())
    {
      return fail(exitcode::badInput, why);
    }
  }
  vtkRenderWindow* window = start.window;
  window->SetSize(options.width, options.height);
  window->SetWindowName("LabLight");
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.05, 0.05, 0.08);
  window->AddRenderer(renderer);

  for (const std::string& file : options.files)
  {
    if (std::string why = importModel(file, renderer, { !options.quiet, options.verbose }); !why.empty())
    {
      return fail(exitcode::badInput, why);
    }
  }
  // The lab's lighting by default; with no light options yet, one headlight lights the scene.
  renderer->AddLight(makeHeadlight());
  applyLabShading(renderer);
  renderer->ResetCamera();

  if (!onScreen)
  {
    if (std::string why = output.write(window); !why.empty())
    {
      return fail(exitcode::badInput, why);
    }
    if (options.verbose)
    {
      std::cerr << "lablight: wrote " << options.output << " (" << backendName(start.backend) << ")\n";
    }
    return exitcode::done;
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();
  interactor->Start();
  return exitcode::done;
}
