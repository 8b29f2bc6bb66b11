// The lab's lights as vtkLabLights, from their parameters (LabLightParameters.h).
#ifndef LabLights_h
#define LabLights_h

#include "LabAttenuation.h"
#include "LabLightParameters.h"
#include "vtkLabLight.h"

#include <vtkSmartPointer.h>

namespace lablight
{
/// The most lights of each kind the lab shader draws (shaders/LabLightingDec.glsl gets
/// them as #defines; point lights come in a texture, vtkLabLightGrid); more are dropped
/// with one warning.
constexpr int maxDirectionalLights = 8;
constexpr int maxPointLights = 1024;
/// Up to this many point lights come as uniforms, every one lit everywhere: faster than the
/// light grid's textures on llvmpipe where there are few (README, "Many lights").
constexpr int maxUnrolledPointLights = 8;
constexpr int maxSpotLights = 8;
/// The most lights of all kinds together that cast shadows in a frame; more cast none,
/// with one warning.
constexpr int maxShadowedLights = 8;

/// The light the parameters describe: world space, or camera space when it follows the
/// camera (VTK's camera light); a point light's range picks its Ogre3D row.
vtkSmartPointer<vtkLabLight> makeLight(const LightParameters& parameters);

/// A scene light infinitely far away, travelling along `direction` (world space).
vtkSmartPointer<vtkLabLight> makeDirectionalLight(const Vec3& direction, const Vec3& colour = { 1, 1, 1 },
  double ambient = defaultAmbientStrength, double specular = defaultSpecularStrength);

/// A scene point light at `position` (world space), fading with distance.
vtkSmartPointer<vtkLabLight> makePointLight(const Vec3& position, const Attenuation& attenuation,
  const Vec3& colour = { 1, 1, 1 }, double ambient = defaultAmbientStrength, double specular = defaultSpecularStrength);

/// A directional light that follows the camera, shining along the view direction.
vtkSmartPointer<vtkLabLight> makeHeadlight(
  const Vec3& colour = { 1, 1, 1 }, double ambient = defaultAmbientStrength, double specular = defaultSpecularStrength);
}

#endif
