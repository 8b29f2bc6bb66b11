// The renderer's switched-on vtkLights, moved into eye space in the lab shader's terms.
#ifndef LabLightRig_h
#define LabLightRig_h

#include "LabLightParameters.h"
#include "LabLights.h" // maxUnrolledPointLights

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

  int shadowMaps = 0;   // the lights with a shadow map (LightParameters::shadowMap numbers them)
  int shadowRadius = 0; // their filter's half side (ShadowSettings::kernel / 2), compiled in

  bool empty() const { return directional.empty() && point.empty() && spot.empty(); }
  /// The point lights the shader takes as uniforms, or -1 where it reads them from textures.
  int unrolledPointLights() const { return int(point.size()) <= maxUnrolledPointLights ? int(point.size()) : -1; }
  /// The point lights with a shadow map that the shader reads from the light grid's textures.
  int gridShadowMaps() const;
  /// What the shader's code depends on: the unrolled point lights, the other lights' slots,
  /// which lights have which shadow map and their filter.
  bool sameShaderAs(const LightRig& other) const
  {
    return unrolledPointLights() == other.unrolledPointLights() && directionalSlots == other.directionalSlots &&
      spotSlots == other.spotSlots && shadowMaps == other.shadowMaps && shadowRadius == other.shadowRadius &&
      shadowMapsOf() == other.shadowMapsOf();
  }
  /// Each light's shadow map (-1 none), directional, unrolled point and spot lights in turn.
  std::vector<int> shadowMapsOf() const;
};

/// The renderer's switched-on lights for its active camera, the first maxDirectionalLights,
/// maxPointLights and maxSpotLights of each kind; more give one warning per process.
/// A plain vtkLight's ambient strength is the lab's divided among the lights that are on
/// with none of their own (vtkLabLight::HasOwnAmbientStrength), so that a vtkLightKit's
/// five lights give the ambient of one.
/// Lights that cast shadows (vtkLabLight::Shadows) get a shadow map each in this order, up
/// to maxShadowedLights (more cast none, with one warning per process).
LightRig eyeSpaceLights(vtkRenderer* renderer);

/// The same lights in world space, for the shadow maps.
LightRig worldSpaceLights(vtkRenderer* renderer);
}

#endif
