// The renderer's switched-on vtkLights, moved into eye space in the lab shader's terms.
#ifndef LabLightRig_h
#define LabLightRig_h

#include "LabLightParameters.h"

#include <vector>

class vtkRenderer;
class vtkShaderProgram;

namespace lablight
{
/// The lights in eye space, in the lab's parameters (the shader's DirLight and PointLight
/// uniforms take them as floats); a point light's attenuation is its own, not a range.
struct LightRig
{
  std::vector<LightParameters> directional;
  std::vector<LightParameters> point;
};

/// The renderer's lights for its active camera, the first maxDirectionalLights and
/// maxPointLights of each kind; more, or spot lights, give one warning per process.
LightRig eyeSpaceLights(vtkRenderer* renderer);

/// Sets the lab shader's light uniforms (dirLights[i], pointLights[i]) to the rig.
void sendLightRig(vtkShaderProgram* program, const LightRig& rig);
}

#endif
