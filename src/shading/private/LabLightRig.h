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
  std::vector<LightParameters> spot;
  /// Each directional and spot light's place among the renderer's lights (vtkShadowMapPass's index).
  std::vector<int> directionalSlots;
  std::vector<int> spotSlots;

  bool empty() const { return directional.empty() && point.empty() && spot.empty(); }
  /// What the shader's code depends on: whether there is a light, and the other lights' slots
  /// (point lights are read from textures).
  bool sameShaderAs(const LightRig& other) const
  {
    return point.empty() == other.point.empty() && directionalSlots == other.directionalSlots &&
      spotSlots == other.spotSlots;
  }
};

/// The renderer's switched-on lights for its active camera, the first maxDirectionalLights,
/// maxPointLights and maxSpotLights of each kind; more give one warning per process.
/// A plain vtkLight's ambient strength is the lab's divided among the plain vtkLights that
/// are on, so that a vtkLightKit's five lights give the ambient of one.
LightRig eyeSpaceLights(vtkRenderer* renderer);
}

#endif
