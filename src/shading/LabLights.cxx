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
  if (parameters.isPoint())
  {
    const Attenuation attenuation =
      parameters.range ? attenuationForRange(*parameters.range).preset.attenuation : parameters.attenuation;
    light->SetPositional(true);
    light->SetConeAngle(180); // >= 90: shines in all directions
    light->SetPosition(parameters.position.data());
    light->SetAttenuationValues(attenuation.constant, attenuation.linear, attenuation.quadratic);
  }
  else
  {
    const Vec3& direction = parameters.direction;
    light->SetPositional(false);
    // vtkLight's direction is FocalPoint - Position.
    light->SetPosition(-direction[0], -direction[1], -direction[2]);
    light->SetFocalPoint(0, 0, 0);
  }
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
