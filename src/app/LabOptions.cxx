#include "LabOptions.h"

#include "LabExitCode.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>

namespace lablight
{
namespace
{
constexpr int maximumSide = 16384; // beyond this llvmpipe's framebuffers fail

std::string parseResolution(const std::string& text, int& width, int& height)
{
  std::istringstream in(text);
  char comma = 0;
  long w = 0;
  long h = 0;
  if (!(in >> w >> comma >> h) || comma != ',' || !(in >> std::ws).eof())
  {
    return "expected W,H (two positive integers), got '" + text + "'";
  }
  if (w < 1 || h < 1 || w > maximumSide || h > maximumSide)
  {
    return "each side must be between 1 and " + std::to_string(maximumSide) + ", got '" + text + "'";
  }
  width = static_cast<int>(w);
  height = static_cast<int>(h);
  return {};
}
}

std::optional<int> parseOptions(int argc, char** argv, Options& options)
{
  CLI::App app("LabLight: look at meshes under the lighting of the OpenGL lab.", "lablight");
  std::string resolution = "1280,720";
  std::string backend = "auto";
  app.add_option("files", options.files, "OBJ models to show");
  app.add_option("--output", options.output, "render offscreen to this PNG and exit");
  app.add_option("--resolution", resolution, "image or window size W,H")
    ->capture_default_str();
  app.add_option("--backend", backend, "render backend: auto, osmesa, egl or x")
    ->capture_default_str();
  app.add_flag("--verbose", options.verbose, "print what VTK and LabLight report");
  app.add_flag("--quiet", options.quiet, "print errors only");
  app.set_version_flag("--version", std::string("lablight ") + LABLIGHT_VERSION);
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp& e)
  {
    return app.exit(e);
  }
  catch (const CLI::CallForVersion& e)
  {
    return app.exit(e);
  }
  catch (const CLI::ParseError& e)
  {
    std::cerr << "lablight: " << e.what() << " (see --help)\n";
    return exitcode::badUsage;
  }
  if (std::string why = parseResolution(resolution, options.width, options.height); !why.empty())
  {
    std::cerr << "lablight: --resolution: " << why << "\n";
    return exitcode::badUsage;
  }
  if (auto chosen = parseBackend(backend))
  {
    options.backend = *chosen;
  }
  else
  {
    std::cerr << "lablight: --backend: unknown backend '" << backend
              << "' (expected auto, osmesa, egl or x)\n";
    return exitcode::badUsage;
  }
  return std::nullopt;
}
}
