#include "LabOptions.h"

#include "LabExitCode.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <sstream>

namespace lablight
{
namespace
{
constexpr int maximumSide = 16384; // beyond this llvmpipe's framebuffers fail

struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

void parseResolution(const std::string& text, int& width, int& height)
{
  std::istringstream in(text);
  char comma = 0;
  long w = 0;
  long h = 0;
  if (!(in >> w >> comma >> h) || comma != ',' || !(in >> std::ws).eof())
  {
    throw UsageError("--resolution: expected W,H (two positive integers), got '" + text + "'");
  }
  if (w < 1 || h < 1 || w > maximumSide || h > maximumSide)
  {
    throw UsageError(
      "--resolution: each side must be between 1 and " + std::to_string(maximumSide) + ", got '" + text + "'");
  }
  if (w * h > maximumOutputPixels) // refused before a framebuffer is allocated
  {
    throw UsageError("--resolution: " + std::to_string(w) + "x" + std::to_string(h) + " is " + std::to_string(w * h) +
      " pixels, above the budget of " + std::to_string(maximumOutputPixels) + " (8192x8192)");
  }
  width = static_cast<int>(w);
  height = static_cast<int>(h);
}

Vec3 parseVec3(const std::string& option, const std::string& text)
{
  auto numbers = parseNumbers(text, 3);
  if (!numbers)
  {
    throw UsageError(option + ": expected three numbers X,Y,Z, got '" + text + "'");
  }
  return { (*numbers)[0], (*numbers)[1], (*numbers)[2] };
}

// Options given as text, turned into values once CLI11 has read them.
struct Texts
{
  std::string resolution = "1280,720";
  std::string backend = "auto";
  std::string background;
  std::vector<std::string> lights;
  std::string cameraPosition;
  std::string cameraFocalPoint;
  std::string cameraViewUp;
  std::string cameraViewAngle;
  std::string maxTexturePixels;
};

std::int64_t parseMaxTexturePixels(const std::string& text)
{
  std::istringstream in(text);
  long long pixels = 0;
  if (!(in >> pixels) || !(in >> std::ws).eof() || pixels < 1)
  {
    throw UsageError("--max-texture-pixels: expected a positive whole number of pixels, got '" + text + "'");
  }
  return pixels;
}

void convert(const Texts& texts, Options& options)
{
  parseResolution(texts.resolution, options.width, options.height);
  auto backend = parseBackend(texts.backend);
  if (!backend)
  {
    throw UsageError("--backend: unknown backend '" + texts.backend + "' (expected auto, osmesa, egl or x)");
  }
  options.backend = *backend;
  if (options.shading && *options.shading != "blinn-phong" && *options.shading != "phong")
  {
    throw UsageError("--shading: unknown model '" + *options.shading + "' (expected blinn-phong or phong)");
  }
  if (!texts.background.empty())
  {
    options.background = parseVec3("--background", texts.background);
    for (double c : *options.background)
    {
      if (c < 0 || c > 1)
      {
        throw UsageError("--background: each component must be between 0 and 1, got '" + texts.background + "'");
      }
    }
  }
  try
  {
    for (const std::string& light : texts.lights)
    {
      options.lights.push_back(parseLightOption(light));
    }
  }
  catch (const SceneError& e)
  {
    throw UsageError(e.what());
  }
  if (!texts.cameraPosition.empty())
  {
    options.camera.position = parseVec3("--camera-position", texts.cameraPosition);
  }
  if (!texts.cameraFocalPoint.empty())
  {
    options.camera.focalPoint = parseVec3("--camera-focal-point", texts.cameraFocalPoint);
  }
  if (!texts.cameraViewUp.empty())
  {
    options.camera.viewUp = parseVec3("--camera-view-up", texts.cameraViewUp);
    if (*options.camera.viewUp == Vec3{ 0, 0, 0 })
    {
      throw UsageError("--camera-view-up: a direction cannot be zero");
    }
  }
  if (!texts.cameraViewAngle.empty())
  {
    auto degrees = parseNumbers(texts.cameraViewAngle, 1);
    if (!degrees || !((*degrees)[0] > 0 && (*degrees)[0] < 180))
    {
      throw UsageError("--camera-view-angle: expected degrees between 0 and 180, got '" + texts.cameraViewAngle + "'");
    }
    options.camera.viewAngle = (*degrees)[0];
  }
  if (options.referenceThreshold < 0)
  {
    throw UsageError("--reference-threshold: expected a number of at least 0");
  }
  if (!texts.maxTexturePixels.empty())
  {
    options.maxTexturePixels = parseMaxTexturePixels(texts.maxTexturePixels);
  }
  std::error_code error;
  if (!options.textureRoot.empty() && !std::filesystem::is_directory(options.textureRoot, error))
  {
    throw UsageError("--texture-root: '" + options.textureRoot + "' is not a folder");
  }
  if (options.verbose && options.quiet)
  {
    throw UsageError("--verbose and --quiet: give one of them");
  }
}
}

std::optional<int> parseOptions(int argc, char** argv, Options& options)
{
  CLI::App app("LabLight: meshes and scenes under the lighting of the OpenGL lab "
               "(Blinn-Phong, point lights, diffuse and specular maps).",
    "lablight");
  Texts texts;
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast); // a repeated option: the last wins
  app.add_option("files", options.files, ".obj models and .json scenes (none: the lab8 demo scene)")
    ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--output", options.output, "render offscreen to this PNG and exit");
  app.add_option("--resolution", texts.resolution, "image or window size W,H")->capture_default_str();
  app.add_option("--backend", texts.backend, "render backend: auto, osmesa, egl or x")->capture_default_str();
  app.add_option("--shading", options.shading, "specular model: blinn-phong or phong");
  app.add_flag("--no-maps", options.noMaps, "ignore diffuse and specular maps");
  app.add_option("--background", texts.background, "background colour R,G,B in 0..1");
  app
    .add_option("--light", texts.lights,
      "replaces the scene's lights (repeatable): dir:DX,DY,DZ[:color=R,G,B][:ambient=A][:specular=S] "
      "or point:X,Y,Z[:range=R|:att=KC,KL,KQ][:color=R,G,B][:ambient=A][:specular=S]")
    ->allow_extra_args(false) // one value per --light, so that files may follow
    ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--camera-position", texts.cameraPosition, "camera position X,Y,Z");
  app.add_option("--camera-focal-point", texts.cameraFocalPoint, "camera focal point X,Y,Z");
  app.add_option("--camera-view-up", texts.cameraViewUp, "camera view up X,Y,Z");
  app.add_option("--camera-view-angle", texts.cameraViewAngle, "camera view angle in degrees");
  app.add_option(
    "--reference", options.reference, "compare the render with this baseline PNG; exit 4 when they differ");
  app
    .add_option(
      "--reference-threshold", options.referenceThreshold, "the largest error that still matches (see README)")
    ->capture_default_str();
  app.add_option("--max-texture-pixels", texts.maxTexturePixels,
    "refuse maps larger than this many pixels, before decoding (default " + std::to_string(options.maxTexturePixels) +
      ", 16384x16384)");
  app.add_option("--texture-root", options.textureRoot,
    "read maps only from inside this folder (links and .. resolved), for untrusted models");
  app.add_flag("--verbose", options.verbose, "print what VTK and LabLight report");
  app.add_flag("--quiet", options.quiet, "print errors only");
  app.set_version_flag("--version", std::string("lablight ") + LABLIGHT_VERSION);
  try
  {
    app.parse(argc, argv);
    convert(texts, options);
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
  catch (const UsageError& e)
  {
    std::cerr << "lablight: " << e.what() << "\n";
    return exitcode::badUsage;
  }
  return std::nullopt;
}
}
