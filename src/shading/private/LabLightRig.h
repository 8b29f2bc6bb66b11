// The renderer's switched-on vtkLights, moved into eye space in the lab shader's terms.
#ifndef LabLightRig_h
#define LabLightRig_h

#include "LabLights.h"

#include <array>
#include <vector>

class vtkRenderer;
class vtkShaderProgram;

namespace lablight
{
using Vec3f = std::array<float, 3>;

struct DirectionalLight
{
  Vec3f direction; // eye space, the way the light travels
  Vec3f colour;
  float ambientStrength;
  float specularStrength;
};

struct PointLight
{
  Vec3f position; // eye space
  Vec3f colour;
  Vec3f attenuation; // Kc, Kl, Kq
  float ambientStrength;
  float specularStrength;
};

struct LightRig
{
  std::vector<DirectionalLight> directional;
  std::vector<PointLight> point;
};

/// The renderer's lights for its active camera, the first maxDirectionalLights and
/// maxPointLights of each kind; more, or spot lights, give one warning per process.
LightRig eyeSpaceLights(vtkRenderer* renderer);

/// Sets the lab shader's light uniforms (dirLights[i], pointLights[i]) to the rig.
void sendLightRig(vtkShaderProgram* program, const LightRig& rig);
}

#endif
