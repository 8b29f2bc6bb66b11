// The renderer's switched-on vtkLights, moved into eye space in the lab shader's terms.
#ifndef LabLightRig_h
#define LabLightRig_h

#include "LabLightParameters.h"

#include <vector>

class vtkRenderer;

namespace lablight
{
/// The lights in eye space, in the lab's parameters (the shader's uniforms take them as
/// floats); a point light's attenuation is its own, not a range.
struct LightRig
{
  std::vector<LightParameters> directional;
  std::vector<LightParameters> point;
  /// Each directional light's place among the renderer's lights (vtkShadowMapPass's index).
  std::vector<int> directionalSlots;

  /// What the shader's code depends on: the counts and the slots.
  bool sameShaderAs(const LightRig& other) const
  {
    return directional.size() == other.directional.size() && point.size() == other.point.size() &&
      directionalSlots == other.directionalSlots;
  }
};

/// The renderer's switched-on lights for its active camera, the first maxDirectionalLights
/// and maxPointLights of each kind; more, or spot lights, give one warning per process.
/// A plain vtkLight's ambient strength is the lab's divided among the plain vtkLights that
/// are on, so that a vtkLightKit's five lights give the ambient of one.
LightRig eyeSpaceLights(vtkRenderer* renderer);
}

#endif
