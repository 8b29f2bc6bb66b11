// The command line of lablight.
#ifndef LabOptions_h
#define LabOptions_h

#include "LabAntiAliasing.h"
#include "LabBackend.h"
#include "LabColorSpace.h"
#include "LabMetrics.h"
#include "LabScene.h"
#include "LabShadingModel.h"
#include "vtkLabOBJImporter.h"

#include <cstdint>

#include <optional>
#include <string>
#include <vector>

namespace lablight
{
struct Options
{
  std::vector<std::string> files; // .obj models and .json scenes; none: the lab8 demo
  std::string output;             // empty: open a window
  int width = 1280;
  int height = 720;
  Backend backend = Backend::Auto;
  std::optional<ShadingModel> shading; // over the scene's
  bool noMaps = false;
  bool shadows = false;                     // every light casts shadows
  std::optional<int> shadowResolution;      // over the scene's
  std::optional<int> shadowKernel;          // over the scene's
  std::optional<ColorSpace> colorSpace;     // over the scene's
  std::optional<AntiAliasing> antiAliasing; // over the scene's
  std::optional<Vec3> background;
  std::vector<LightParameters> lights; // given: they replace the scene's
  CameraSpec camera;                   // each part given replaces the scene's
  DataLook look;                       // each part given replaces every data object's
  InteractionSpec interaction;         // each part given replaces the scene's
  std::string reference;               // a baseline PNG to compare the render with
  ReferenceSettings referenceSettings; // its threshold is the metric's default unless given
  std::int64_t maxTexturePixels = vtkLabOBJImporter::DefaultMaxTexturePixels; // a larger map is refused
  std::string textureRoot; // given: maps only from inside this folder
  bool verbose = false;
  bool quiet = false;
  std::string compare;          // a PNG compared with --reference instead of a render
  std::string batch;            // a manifest: run its cases instead of one render
  std::string report;           // the batch's report folder
  int jobs = 1;                 // cases run at once
  bool updateBaselines = false; // the batch writes its renders as the baselines
  bool processPerCase = false;  // the batch starts a lablight for each case, not workers
  bool batchWorker = false;     // render the cases a batch sends on stdin (LabBatchWorker.h)
};

/// The largest image --resolution may ask for (8192x8192): the framebuffers and the
/// image read back take about 20 bytes a pixel, 1.3 GB at this size.
constexpr std::int64_t maximumOutputPixels = std::int64_t(8192) * 8192;

/// Parses argv; returns an exit code when the program should stop now (help, version, with
/// the text already printed), or nothing to go on. Throws Error (bad usage) for a bad option.
std::optional<int> parseOptions(int argc, char** argv, Options& options);
}

#endif
