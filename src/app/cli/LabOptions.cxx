#include "LabOptions.h"

#include "LabBatchWorker.h"

#include "LabError.h"
#include "LabExitCode.h"
#include "LabLightOption.h"
#include "LabNumbers.h"
#include "LabValueRanges.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace lablight
{
namespace
{
constexpr int maximumSide = 16384; // beyond this llvmpipe's framebuffers fail

// A bad option: exit code 2 with its line.
[[noreturn]] void usageError(const std::string& line)
{
  throw Error(exitcode::badUsage, line);
}

void parseResolution(const std::string& text, int& width, int& height)
{
  std::istringstream in(text);
  char comma = 0;
  long w = 0;
  long h = 0;
  if (!(in >> w >> comma >> h) || comma != ',' || !(in >> std::ws).eof())
  {
    usageError("--resolution: expected W,H (two positive integers), got '" + text + "'");
  }
  if (w < 1 || h < 1 || w > maximumSide || h > maximumSide)
  {
    usageError("--resolution: each side must be between 1 and " + std::to_string(maximumSide) + ", got '" + text + "'");
  }
  if (w * h > maximumOutputPixels) // refused before a framebuffer is allocated
  {
    usageError("--resolution: " + std::to_string(w) + "x" + std::to_string(h) + " is " + std::to_string(w * h) +
      " pixels, above the budget of " + std::to_string(maximumOutputPixels) + " (8192x8192)");
  }
  width = static_cast<int>(w);
  height = static_cast<int>(h);
}

// Three numbers; a point or direction's each in the scene file's coordinate range.
Vec3 parseVec3(const std::string& option, const std::string& text, std::optional<ValueRange> bounds = range::coordinate)
{
  auto numbers = parseNumbers(text, 3);
  if (!numbers)
  {
    usageError(option + ": expected three numbers X,Y,Z, got '" + text + "'");
  }
  for (double c : *numbers)
  {
    if (bounds && !inside(c, *bounds))
    {
      usageError(option + ": " + outOfRange(c, *bounds));
    }
  }
  return { (*numbers)[0], (*numbers)[1], (*numbers)[2] };
}

// The checks a scene file's camera gets, on the camera the options give.
void checkCamera(const CameraSpec& camera)
{
  if (!camera.position || !camera.focalPoint)
  {
    return;
  }
  if (std::string why = lookProblem(*camera.position, *camera.focalPoint); !why.empty())
  {
    usageError("--camera-focal-point: " + why);
  }
  if (std::string why = camera.viewUp ? viewUpProblem(*camera.position, *camera.focalPoint, *camera.viewUp) : "";
      !why.empty())
  {
    usageError("--camera-view-up: " + why);
  }
}

// Options given as text, turned into values once CLI11 has read them.
struct Texts
{
  std::string resolution = "1280,720";
  std::string backend = "auto";
  std::string shading;
  std::string colorSpace;
  std::string antiAliasing;
  std::string background;
  std::vector<std::string> lights;
  std::string cameraPosition;
  std::string cameraFocalPoint;
  std::string cameraViewUp;
  std::string cameraViewAngle;
  std::string up;
  std::string maxTexturePixels;
  std::string shadowResolution;
  std::string shadowKernel;
  std::string referenceMetric = "vtk";
  std::string referenceThreshold;
  std::string referenceTolerance;
  std::string scalars;
  std::string colormap;
  std::string range;
  bool scalarBar = false;
  std::string nanColour;
  std::string representation;
  std::string pointSize;
  std::string lineWidth;
  std::string opacity;
  std::string material;
  std::string iso;
  std::string isoArray;
  std::string frameBudget;
  bool noImageReduction = false;
  bool noDecimation = false;
  bool fps = false;
};

std::int64_t parseMaxTexturePixels(const std::string& text)
{
  std::istringstream in(text);
  long long pixels = 0;
  if (!(in >> pixels) || !(in >> std::ws).eof() || pixels < 1)
  {
    usageError("--max-texture-pixels: expected a positive whole number of pixels, got '" + text + "'");
  }
  return pixels;
}

// --batch goes with --report, and with no single render's FILE, --output or --reference.
void checkBatch(const Options& options)
{
  if (options.batch.empty())
  {
    if (!options.report.empty() || options.updateBaselines || options.processPerCase || options.jobs != 1)
    {
      usageError(std::string(!options.report.empty() ? "--report"
                     : options.updateBaselines       ? "--update-baselines"
                     : options.processPerCase        ? "--process-per-case"
                                                     : "-j") +
        " goes with --batch");
    }
    return;
  }
  if (options.report.empty())
  {
    usageError("--batch: give --report DIR too");
  }
  if (!options.files.empty() || !options.output.empty() || !options.reference.empty())
  {
    usageError(
      "--batch: the manifest names each case's files, output and baseline; give no FILE, --output or --reference");
  }
  if (options.jobs < 1 || options.jobs > 256)
  {
    usageError("-j: expected 1 to 256 cases at once");
  }
}

// One number of an option, inside `bounds`.
double parseNumber(const std::string& option, const std::string& text, ValueRange bounds)
{
  auto number = parseNumbers(text, 1);
  if (!number)
  {
    usageError(option + ": expected a number, got '" + text + "'");
  }
  if (!inside((*number)[0], bounds))
  {
    usageError(option + ": " + outOfRange((*number)[0], bounds));
  }
  return (*number)[0];
}

// Kd=R,G,B:Ks=R,G,B:Ns=N:Ke=R,G,B, each part optional, in any order.
MaterialSpec parseMaterial(const std::string& text)
{
  MaterialSpec material;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, ':');)
  {
    const size_t equals = part.find('=');
    const std::string key = part.substr(0, equals);
    const std::string value = equals == std::string::npos ? "" : part.substr(equals + 1);
    if (key == "Kd" || key == "Ks" || key == "Ke")
    {
      const Vec3 colour = parseVec3("--material " + key, value, range::unitColour);
      (key == "Kd" ? material.kd : key == "Ks" ? material.ks : material.emission) = colour;
    }
    else if (key == "Ns")
    {
      material.ns = parseNumber("--material Ns", value, range::shininess);
    }
    else
    {
      usageError("--material: expected Kd=R,G,B, Ks=R,G,B, Ns=N or Ke=R,G,B parts joined by ':', got '" + part + "'");
    }
  }
  return material;
}

// Every comma-separated number of `text`, at least one.
std::vector<double> parseList(const std::string& option, const std::string& text)
{
  const size_t count = static_cast<size_t>(std::count(text.begin(), text.end(), ',')) + 1;
  auto numbers = parseNumbers(text, count);
  if (!numbers)
  {
    usageError(option + ": expected numbers V1,V2,..., got '" + text + "'");
  }
  return *numbers;
}

void convertLook(const Texts& texts, DataLook& look)
{
  if (!texts.scalars.empty())
  {
    look.scalars = parseScalars(texts.scalars);
    if (!look.scalars)
    {
      usageError(
        "--scalars: expected NAME, point:NAME or cell:NAME, then :K or :magnitude, got '" + texts.scalars + "'");
    }
  }
  if (!texts.colormap.empty())
  {
    look.colormap = parseColormap(texts.colormap);
    if (!look.colormap)
    {
      usageError("--colormap: unknown colormap '" + texts.colormap + "' (expected " + colormapNames() + ")");
    }
  }
  if (!texts.range.empty())
  {
    auto bounds = parseNumbers(texts.range, 2);
    if (!bounds || (*bounds)[0] > (*bounds)[1])
    {
      usageError("--range: expected MIN,MAX with MIN at most MAX, got '" + texts.range + "'");
    }
    look.range = { (*bounds)[0], (*bounds)[1] };
  }
  if (texts.scalarBar)
  {
    look.scalarBar = true;
  }
  if (!texts.nanColour.empty())
  {
    look.nanColour = parseVec3("--nan-color", texts.nanColour, range::unitColour);
  }
  if (!texts.representation.empty())
  {
    look.representation = parseRepresentation(texts.representation);
    if (!look.representation)
    {
      usageError("--representation: unknown representation '" + texts.representation +
        "' (expected surface, wireframe, points or surface-with-edges)");
    }
  }
  if (!texts.pointSize.empty())
  {
    look.pointSize = parseNumber("--point-size", texts.pointSize, range::pixels);
  }
  if (!texts.lineWidth.empty())
  {
    look.lineWidth = parseNumber("--line-width", texts.lineWidth, range::pixels);
  }
  if (!texts.opacity.empty())
  {
    look.opacity = parseNumber("--opacity", texts.opacity, range::unitColour);
  }
  if (!texts.material.empty())
  {
    look.material = parseMaterial(texts.material);
  }
  if (!texts.iso.empty())
  {
    look.iso = parseList("--iso", texts.iso);
  }
  if (!texts.isoArray.empty())
  {
    look.isoArray = texts.isoArray;
  }
}

void convert(const Texts& texts, Options& options)
{
  convertLook(texts, options.look);
  parseResolution(texts.resolution, options.width, options.height);
  auto backend = parseBackend(texts.backend);
  if (!backend)
  {
    usageError("--backend: unknown backend '" + texts.backend + "' (expected auto, osmesa, egl or x)");
  }
  options.backend = *backend;
  if (!texts.shading.empty())
  {
    options.shading = parseShadingModel(texts.shading);
    if (!options.shading)
    {
      usageError("--shading: unknown model '" + texts.shading + "' (expected blinn-phong or phong)");
    }
  }
  if (!texts.colorSpace.empty())
  {
    options.colorSpace = parseColorSpace(texts.colorSpace);
    if (!options.colorSpace)
    {
      usageError("--color-space: unknown colour space '" + texts.colorSpace + "' (expected linear or srgb)");
    }
  }
  if (!texts.antiAliasing.empty())
  {
    options.antiAliasing = parseAntiAliasing(texts.antiAliasing);
    if (!options.antiAliasing)
    {
      usageError("--anti-aliasing: unknown mode '" + texts.antiAliasing + "' (expected none, fxaa or msaa)");
    }
  }
  if (!texts.background.empty())
  {
    options.background = parseVec3("--background", texts.background, std::nullopt);
    for (double c : *options.background)
    {
      if (!inside(c, range::unitColour))
      {
        usageError("--background: each component must be between 0 and 1, got '" + texts.background + "'");
      }
    }
  }
  for (const std::string& light : texts.lights)
  {
    options.lights.push_back(parseLightOption(light));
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
    if (std::string why = directionProblem(*options.camera.viewUp); !why.empty())
    {
      usageError("--camera-view-up: " + why);
    }
  }
  if (!texts.cameraViewAngle.empty())
  {
    auto degrees = parseNumbers(texts.cameraViewAngle, 1);
    if (!degrees)
    {
      usageError("--camera-view-angle: expected a number of degrees, got '" + texts.cameraViewAngle + "'");
    }
    if (!inside((*degrees)[0], range::viewAngle))
    {
      usageError("--camera-view-angle: " + outOfRange((*degrees)[0], range::viewAngle));
    }
    options.camera.viewAngle = (*degrees)[0];
  }
  if (!texts.up.empty())
  {
    options.camera.upAxis = parseUpAxis(texts.up);
    if (!options.camera.upAxis)
    {
      usageError("--up: unknown axis '" + texts.up + "' (expected +x, -x, +y, -y, +z or -z)");
    }
  }
  checkCamera(options.camera);
  if (!texts.frameBudget.empty())
  {
    options.interaction.frameBudgetMs = parseNumber("--frame-budget", texts.frameBudget, range::frameBudget);
  }
  if (texts.noImageReduction)
  {
    options.interaction.imageReduction = false;
  }
  if (texts.noDecimation)
  {
    options.interaction.decimation = false;
  }
  if (texts.fps)
  {
    options.interaction.fps = true;
  }
  ReferenceSettings& reference = options.referenceSettings;
  const auto metric = parseMetric(texts.referenceMetric);
  if (!metric)
  {
    usageError("--reference-metric: unknown metric '" + texts.referenceMetric + "' (expected vtk, ssim or pixels)");
  }
  reference.metric = *metric;
  reference.threshold = defaultThreshold(*metric);
  if (!texts.referenceThreshold.empty())
  {
    const auto threshold = parseNumbers(texts.referenceThreshold, 1);
    if (!threshold || !((*threshold)[0] >= 0)) // NaN too
    {
      usageError("--reference-threshold: expected a number of at least 0");
    }
    reference.threshold = (*threshold)[0];
  }
  if (!texts.referenceTolerance.empty())
  {
    const auto tolerance = parseNumbers(texts.referenceTolerance, 1);
    if (!tolerance || !inside((*tolerance)[0], { 0, 255 }) || std::floor((*tolerance)[0]) != (*tolerance)[0])
    {
      usageError(
        "--reference-tolerance: expected a whole number from 0 to 255, got '" + texts.referenceTolerance + "'");
    }
    reference.tolerance = static_cast<int>((*tolerance)[0]);
  }
  if (!texts.maxTexturePixels.empty())
  {
    options.maxTexturePixels = parseMaxTexturePixels(texts.maxTexturePixels);
  }
  if (!texts.shadowResolution.empty())
  {
    const auto side = parseNumbers(texts.shadowResolution, 1);
    if (!side || !inside((*side)[0], { 16, 16384 }) || std::floor((*side)[0]) != (*side)[0])
    {
      usageError("--shadow-resolution: expected a whole number of texels from 16 to 16384, got '" +
        texts.shadowResolution + "'");
    }
    options.shadowResolution = int((*side)[0]);
  }
  if (!texts.shadowKernel.empty())
  {
    const auto side = parseNumbers(texts.shadowKernel, 1);
    if (!side || ((*side)[0] != 1 && (*side)[0] != 3 && (*side)[0] != 5 && (*side)[0] != 7))
    {
      usageError("--shadow-kernel: expected 1, 3, 5 or 7, got '" + texts.shadowKernel + "'");
    }
    options.shadowKernel = int((*side)[0]);
  }
  std::error_code error;
  if (!options.textureRoot.empty() && !std::filesystem::is_directory(options.textureRoot, error))
  {
    usageError("--texture-root: '" + options.textureRoot + "' is not a folder");
  }
  if (options.verbose && options.quiet)
  {
    usageError("--verbose and --quiet: give one of them");
  }
  checkBatch(options);
  if (!options.compare.empty() &&
    (options.reference.empty() || !options.files.empty() || !options.output.empty() || !options.batch.empty()))
  {
    usageError("--compare: give --reference BASELINE, and no FILE, --output or --batch");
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
  app
    .add_option("files", options.files,
      ".obj models, .json scenes, data files (.vtp .vtu .vts .vtr .vti .vtk .vtm .stl .ply) and other tools' scenes "
      "(.gltf .glb .3ds .wrl); none: the lab8 demo scene")
    ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--output", options.output, "render offscreen to this PNG and exit");
  app.add_option("--resolution", texts.resolution, "image or window size W,H")->capture_default_str();
  app.add_option("--backend", texts.backend, "render backend: auto, osmesa, egl or x")->capture_default_str();
  app.add_option("--shading", texts.shading, "specular model: blinn-phong or phong");
  app.add_flag("--no-maps", options.noMaps, "ignore diffuse and specular maps");
  app.add_flag("--shadows", options.shadows, "every light casts shadows");
  app.add_option("--shadow-resolution", texts.shadowResolution,
    "a directional or spot light's shadow map side in texels, a point light's faces half (default 2048)");
  app.add_option("--shadow-kernel", texts.shadowKernel, "the shadows' soft-edge filter side: 1, 3 (default), 5 or 7");
  app.add_option("--color-space", texts.colorSpace, "linear (the lab's) or srgb");
  app.add_option("--anti-aliasing", texts.antiAliasing, "none, fxaa (the default) or msaa");
  app.add_option("--background", texts.background, "background colour R,G,B in 0..1");
  app
    .add_option("--light", texts.lights,
      "replaces the scene's lights (repeatable): dir:DX,DY,DZ[:color=R,G,B][:ambient=A][:specular=S] "
      "or point:X,Y,Z[:range=R|:att=KC,KL,KQ][:color=R,G,B][:ambient=A][:specular=S] "
      "or spot:X,Y,Z:dir=DX,DY,DZ[:cone=INNER,OUTER][:range=R|:att=KC,KL,KQ][:color=R,G,B][:ambient=A][:specular=S]; "
      "any of them [:shadows]")
    ->allow_extra_args(false) // one value per --light, so that files may follow
    ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--scalars", texts.scalars,
    "colour data files by this array: NAME (point data first), point:NAME or cell:NAME, then :K or :magnitude");
  app.add_option("--colormap", texts.colormap, std::string("the colours of --scalars: ") + colormapNames());
  app.add_option("--range", texts.range, "the --scalars values MIN,MAX the colormap spans (default: the data's)");
  app.add_flag("--scalar-bar", texts.scalarBar, "show a bar with the array's name and range");
  app.add_option("--nan-color", texts.nanColour, "the colour of NaN values R,G,B in 0..1 (default 0.5,0.5,0.5)");
  app.add_option("--representation", texts.representation, "surface, wireframe, points or surface-with-edges");
  app.add_option("--point-size", texts.pointSize, "points' size in pixels");
  app.add_option("--line-width", texts.lineWidth, "lines' width in pixels");
  app.add_option("--opacity", texts.opacity, "data files' opacity, 0 to 1");
  app.add_option(
    "--material", texts.material, "data files' material: Kd=R,G,B:Ks=R,G,B:Ns=N:Ke=R,G,B, each part optional");
  app.add_option("--iso", texts.iso, "draw isosurfaces of a point array at V1,V2,... instead of the outer surface");
  app.add_option("--iso-array", texts.isoArray, "the point array --iso contours (default: the active scalars)");
  app.add_option("--camera-position", texts.cameraPosition, "camera position X,Y,Z");
  app.add_option("--camera-focal-point", texts.cameraFocalPoint, "camera focal point X,Y,Z");
  app.add_option("--camera-view-up", texts.cameraViewUp, "camera view up X,Y,Z");
  app.add_option("--camera-view-angle", texts.cameraViewAngle, "camera view angle in degrees");
  app.add_option("--up", texts.up, "the default view's up axis: +x, -x, +y (default), -y, +z or -z");
  app.add_option("--frame-budget", texts.frameBudget,
    "the window's frames while the camera moves aim at this many ms, 1 to 1000 (default 40)");
  app.add_flag("--no-image-reduction", texts.noImageReduction, "moving frames at the window's full size");
  app.add_flag("--no-decimation", texts.noDecimation, "no lighter copies of large meshes while moving");
  app.add_flag("--fps", texts.fps, "show the frames per second in the legend (key Z)");
  app.add_option(
    "--reference", options.reference, "compare the render with this baseline PNG; exit 4 when they differ");
  app.add_option("--reference-metric", texts.referenceMetric, "how to compare: vtk, ssim or pixels")
    ->capture_default_str();
  app.add_option("--reference-threshold", texts.referenceThreshold,
    "the largest score that still matches (default: the metric's, see README)");
  app.add_option("--reference-tolerance", texts.referenceTolerance,
    "pixels metric: a pixel counts when a channel differs by more than this (0 to 255, default " +
      std::to_string(defaultTolerance) + ")");
  app.add_option("--max-texture-pixels", texts.maxTexturePixels,
    "refuse maps larger than this many pixels, before decoding (default " + std::to_string(options.maxTexturePixels) +
      ", 16384x16384)");
  app.add_option("--texture-root", options.textureRoot,
    "read maps only from inside this folder (links and .. resolved), for untrusted models");
  app.add_option("--compare", options.compare, "compare this PNG, not a render, with --reference");
  app.add_option("--batch", options.batch, "run the cases of this manifest (see README)");
  app.add_option("--report", options.report, "with --batch: write report.json, junit.xml and index.html here");
  app.add_option("-j,--jobs", options.jobs, "with --batch: cases run at once")->capture_default_str();
  app.add_flag("--update-baselines", options.updateBaselines, "with --batch: write the renders as the new baselines");
  app.add_flag("--process-per-case", options.processPerCase,
    "with --batch: a new lablight process for each case, not a few that render case after case");
  app.add_flag(batchWorkerOption, options.batchWorker)->group(""); // the batch's own, not for users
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
    usageError(e.what() + std::string(" (see --help)"));
  }
  return std::nullopt;
}
}
