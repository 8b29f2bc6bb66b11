// Turns a checked Scene into VTK: imported models and their scattered copies, the light
// rig with markers at the point lights, the camera and the background.
#ifndef LabSceneBuilder_h
#define LabSceneBuilder_h

#include "LabDataActors.h"
#include "LabModels.h"
#include "LabScene.h"
#include "LabShadingModel.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <vector>

class vtkActor;
class vtkDataSet;
class vtkLight;
class vtkMatrix4x4;
class vtkRenderer;

namespace lablight
{
/// A data file as built, and what its colouring is rebuilt from (the viewer's keys).
struct BuiltData
{
  std::string path;
  DataLook look;
  std::vector<vtkSmartPointer<vtkDataSet>> blocks;
  DataActors built;
  vtkSmartPointer<vtkMatrix4x4> matrix;
};

struct BuiltScene
{
  std::vector<LightParameters> specs;             // the lights as described
  std::vector<vtkSmartPointer<vtkLight>> lights;  // as built, in the same order
  std::vector<vtkSmartPointer<vtkActor>> markers; // per light: its marker, or null
  double size = 1;                                // the diagonal of the objects' bounds
  ShadingModel model = ShadingModel::BlinnPhong;  // the lab shading's model
  bool maps = true;                               // whether diffuse and specular maps apply
  bool shadows = false;                           // whether shadow maps are drawn
  ColorSpace colorSpace = ColorSpace::Linear;
  std::vector<BuiltData> data; // the data files' objects
};

/// How far the scene has loaded: models placed out of all to place.
using Progress = std::function<void(size_t placed, size_t total)>;

/// How the placements of an OBJ model are drawn: as instances, one actor per part of the
/// model (vtkLabInstancedMapper) with every placement a copy; or one actor per part and
/// placement, the same picture at a per-actor cost (kept for comparisons).
enum class Copies
{
  Instanced,
  Actors
};

/// Fills the renderer, drawn with the lab's shading (its maps off where `maps` is false), and
/// returns what interaction needs; throws Error when a model cannot be imported. Copies of
/// one model share its geometry and materials.
BuiltScene buildScene(const Scene& scene, vtkRenderer* renderer, ImportLog log, const Progress& progress = {},
  bool maps = true, Copies copies = Copies::Instanced);

/// Draws the data object with `look` instead, with the lab shading as given; throws Error
/// (and leaves it as it was) when the look does not fit its data.
void rebuildData(
  BuiltData& data, const DataLook& look, vtkRenderer* renderer, ShadingModel model, bool maps, ColorSpace colorSpace);

/// How far above the front the default camera looks from, in degrees towards the up axis:
/// enough to see the top of a box, little enough that the front stays the front.
constexpr double defaultCameraElevation = 25.0;

/// Points the camera as the scene says; the parts left out come from a reset to fit: from
/// the front and defaultCameraElevation above, with the up axis (+y unless given) up.
void placeCamera(const CameraSpec& camera, vtkRenderer* renderer);

/// The lights used when neither the scene nor the command line gives any: one light
/// from above the camera's left shoulder, following the camera.
std::vector<LightParameters> defaultLightRig();
}

#endif
