// Another tool's lights (a glTF, 3DS or VRML file's, as VTK's importers make them) in the
// lab's terms, so that they light the scene as the lab's own lights do.
#ifndef LabImportedLights_h
#define LabImportedLights_h

#include "LabLightParameters.h"

#include <vector>

class vtkLight;
class vtkMatrix4x4;

namespace lablight
{
/// The lights that are on, as the lab shading reads plain vtkLights (LabLightRig.cxx): the
/// colour times the intensity, VTK's attenuation, a cone under 90 degrees a spot light, and
/// the lab's ambient shared among them. Scene lights are in world space placed by
/// `placement`; camera lights and headlights follow the camera.
std::vector<LightParameters> importedLights(const std::vector<vtkLight*>& lights, vtkMatrix4x4* placement);
}

#endif
