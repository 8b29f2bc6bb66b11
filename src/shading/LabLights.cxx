#include "LabLights.h"

namespace lablight
{
namespace
{
vtkSmartPointer<vtkLabLight> lightOfColour(const Vec3& colour, double ambient, double specular)
{
  auto light = vtkSmartPointer<vtkLabLight>::New();
  light->SetColor(colour.data());
  light->SetIntensity(1.0);
  light->SetAmbientStrength(ambient);
  light->SetSpecularStrength(specular);
  return light;
}
}

vtkSmartPointer<vtkLabLight> makeLight(const LightParameters& parameters)
{
  auto light = lightOfColour(parameters.colour, parameters.ambient, parameters.specular);
  light->SetLightTypeToSceneLight();
  if (parameters.isPositional())
  {
    const Attenuation attenuation =
      parameters.range ? attenuationForRange(*parameters.range).preset.attenuation : parameters.attenuation;
    light->SetPositional(true);
    light->SetConeAngle(180); // >= 90: shines in all directions
    light->SetPosition(parameters.position.data());
    light->SetAttenuationValues(attenuation.constant, attenuation.linear, attenuation.quadratic);
  }
  if (parameters.isSpot())
  {
    const Vec3& p = parameters.position;
    const Vec3& d = parameters.direction;
    light->SetFocalPoint(p[0] + d[0], p[1] + d[1], p[2] + d[2]);
    light->SetConeAngle(parameters.outerCone);
    light->SetInnerConeAngle(parameters.innerCone);
  }
  if (!parameters.isPositional())
  {
    const Vec3& direction = parameters.direction;
    light->SetPositional(false);
    // vtkLight's direction is FocalPoint - Position.
    light->SetPosition(-direction[0], -direction[1], -direction[2]);
    light->SetFocalPoint(0, 0, 0);
  }
  light->SetShadows(parameters.shadows);
  // For VTK's own shadow passes, which make a map for every directional and spot light and
  // darken by its ShadowAttenuation: 0 for a light that casts none.
  light->SetShadowAttenuation(parameters.shadows ? 1.0 : 0.0);
  if (parameters.followCamera)
  {
    light->SetLightTypeToCameraLight(); // the same numbers, read in camera coordinates
  }
  return light;
}

vtkSmartPointer<vtkLabLight> makeDirectionalLight(
  const Vec3& direction, const Vec3& colour, double ambient, double specular)
{
  return makeLight(directionalLight(direction, colour, ambient, specular));
}

vtkSmartPointer<vtkLabLight> makePointLight(
  const Vec3& position, const Attenuation& attenuation, const Vec3& colour, double ambient, double specular)
{
  return makeLight(pointLight(position, attenuation, colour, ambient, specular));
}

vtkSmartPointer<vtkLabLight> makeHeadlight(const Vec3& colour, double ambient, double specular)
{
  auto light = lightOfColour(colour, ambient, specular);
  light->SetLightTypeToHeadlight();
  light->SetPositional(false);
  return light;
}
}
