// A scene as the user describes it: a JSON scene file (schema in the README), or models
// and --light options on the command line. Plain values, checked, not yet built in VTK.
#ifndef LabScene_h
#define LabScene_h

#include "LabAntiAliasing.h"
#include "LabColorSpace.h"
#include "LabDataLook.h"
#include "LabLightParameters.h"
#include "LabShadingModel.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lablight
{
struct ObjectSpec
{
  std::string model; // resolved path
  Vec3 position{ 0, 0, 0 };
  Vec3 rotation{ 0, 0, 0 }; // degrees about X, then Y, then Z
  Vec3 scale{ 1, 1, 1 };
  DataLook look; // a data file's (LabDataFiles.h) colouring, representation and material
};

struct ScatterSpec
{
  std::string model;
  int count = 1;
  unsigned seed = 0;
  Vec3 min{ 0, 0, 0 };
  Vec3 max{ 0, 0, 0 };
  double scale = 1.0;
  bool randomYaw = true;  // each copy turned about Y by a random angle
  double minDistance = 0; // copies at least this far apart, where the box has room
};

struct CameraSpec
{
  std::optional<Vec3> position;
  std::optional<Vec3> focalPoint;
  std::optional<Vec3> viewUp;
  std::optional<double> viewAngle;
  std::optional<Vec3> upAxis; // the default view's up, +y when none (F3D's --up)
};

/// The axis an up axis as F3D writes it stands for ("+x", "-x", ... "-z"); none for any other text.
std::optional<Vec3> parseUpAxis(const std::string& name);

/// What the viewer does while the camera moves (docs/interaction.md); a part left out
/// keeps the viewer's default.
struct InteractionSpec
{
  std::optional<double> frameBudgetMs; // an interactive frame's aim (default 40)
  std::optional<bool> imageReduction;  // fewer pixels while moving (default on)
  std::optional<bool> decimation;      // the large meshes' copies while moving (default on)
  std::optional<bool> fps;             // the frame rate in the legend (default off)
};

struct Scene
{
  CameraSpec camera; // a camera left out is reset to fit the scene
  std::optional<Vec3> background;
  std::optional<ShadingModel> shading;
  std::optional<ColorSpace> colorSpace;               // none given: linear
  std::optional<AntiAliasing> antiAliasing;           // none given: fxaa
  std::optional<std::vector<LightParameters>> lights; // none given: imported scenes' own, else the default rig
  bool shadowsForAll = false;                         // --shadows: every light casts them
  std::optional<int> shadowResolution;                // a directional or spot map's side (ShadowSettings)
  std::optional<int> shadowKernel;                    // the filter's side: 1, 3, 5 or 7
  InteractionSpec interaction;                        // each part given replaces the default
  std::vector<ObjectSpec> objects;
  std::vector<ScatterSpec> scatters;
};

/// The size of the files the scene's objects and scatters read, each counted once (not
/// the maps they name).
std::uintmax_t modelBytes(const Scene& scene);

/// Why the file cannot be read ("path: no such file", ...), or empty when it can.
std::string fileProblem(const std::string& path);

/// Reads and checks a scene file; throws Error (bad input, LabError.h) naming the file and
/// the key path ("lab8.json: lights[1].rnage: unknown key").
Scene loadScene(const std::string& path);

/// The scene of lablight's FILE arguments: .json scenes, .obj models, data files and other
/// tools' scenes (LabDataFiles.h), in order. Objects
/// add up; a later file's camera parts, background, shading and lights replace earlier ones.
Scene sceneFromFiles(const std::vector<std::string>& files);

/// Replaces the scene's camera parts, background, shading, colour space, anti-aliasing,
/// lights and interaction parts by those given.
void overlaySettings(Scene& scene, const Scene& given);
}

#endif
