// Small constructors of the lab's lights, for the app and scene files.
#ifndef LabLights_h
#define LabLights_h

#include "LabAttenuation.h"
#include "vtkLabLight.h"

#include <vtkSmartPointer.h>

#include <array>

namespace lablight
{
using Vec3 = std::array<double, 3>;

/// The most lights of each kind the lab shader draws (shaders/LabLightingDec.glsl gets
/// them as #defines); more are dropped with one warning.
constexpr int maxDirectionalLights = 4;
constexpr int maxPointLights = 32;

/// A scene light infinitely far away, travelling along `direction` (world space).
vtkSmartPointer<vtkLabLight> makeDirectionalLight(const Vec3& direction, const Vec3& colour = { 1, 1, 1 },
  double ambient = vtkLabLight::DefaultAmbientStrength, double specular = vtkLabLight::DefaultSpecularStrength);

/// A scene point light at `position` (world space), fading with distance.
vtkSmartPointer<vtkLabLight> makePointLight(const Vec3& position, const Attenuation& attenuation,
  const Vec3& colour = { 1, 1, 1 }, double ambient = vtkLabLight::DefaultAmbientStrength,
  double specular = vtkLabLight::DefaultSpecularStrength);

/// A directional light that follows the camera, shining along the view direction.
vtkSmartPointer<vtkLabLight> makeHeadlight(const Vec3& colour = { 1, 1, 1 },
  double ambient = vtkLabLight::DefaultAmbientStrength, double specular = vtkLabLight::DefaultSpecularStrength);
}

#endif
