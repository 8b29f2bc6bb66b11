// Turns a checked Scene into VTK: imported models and their scattered copies, the light
// rig with markers at the point lights, the camera and the background.
#ifndef LabSceneBuilder_h
#define LabSceneBuilder_h

#include "LabRender.h"
#include "LabScene.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkLight;
class vtkRenderer;

namespace lablight
{
struct BuiltScene
{
  std::vector<vtkSmartPointer<vtkLight>> lights; // in the scene's order
  std::vector<vtkSmartPointer<vtkActor>> markers; // per light: its marker, or null
  double markerRadius = 0;
};

/// Fills the renderer and returns what interaction needs; throws SceneError when a model
/// cannot be imported. Copies of one model share its geometry and materials.
BuiltScene buildScene(const Scene& scene, vtkRenderer* renderer, ImportLog log);

/// Points the camera as the scene says; the parts left out come from a reset to fit.
void placeCamera(const CameraSpec& camera, vtkRenderer* renderer);

/// The light a LightSpec describes (world space, or camera space when it follows it).
vtkSmartPointer<vtkLight> makeLight(const LightSpec& spec);

/// The lights used when neither the scene nor the command line gives any: one light
/// from above the camera's left shoulder, following the camera.
std::vector<LightSpec> defaultLightRig();
}

#endif
