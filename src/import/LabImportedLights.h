// Another tool's lights (a glTF, 3DS or VRML file's, as VTK's importers make them) in the
// lab's terms, so that they light the scene as the lab's own lights do.
#ifndef LabImportedLights_h
#define LabImportedLights_h

#include "LabLightImportModule.h"
#include "LabLightParameters.h"

#include <vector>

class vtkLight;
class vtkMatrix4x4;

namespace lablight
{
/// The lights that are on, as the lab shading reads plain vtkLights (LabLightRig.cxx): the
/// colour times the intensity, VTK's attenuation, a cone under 90 degrees a spot light, and
/// the lab's strengths (vtkLabLight): a light's own, else the default ambient shared among
/// the lights without one. Scene lights are in world space placed by `placement` (null: as
/// they are); camera lights and headlights follow the camera. vtkLabSceneImporter gives a
/// file's lights through it; lablight places each imported scene's with its object.
LABLIGHTIMPORT_EXPORT std::vector<LightParameters> importedLights(const std::vector<vtkLight*>& lights, vtkMatrix4x4* placement);
}

#endif
