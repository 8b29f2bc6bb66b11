#include "LabLights.h"

namespace lablight
{
namespace
{
vtkSmartPointer<vtkLabLight> makeLight(const Vec3& colour, double ambient, double specular)
{
  auto light = vtkSmartPointer<vtkLabLight>::New();
  light->SetColor(colour.data());
  light->SetIntensity(1.0);
  light->SetAmbientStrength(ambient);
  light->SetSpecularStrength(specular);
  return light;
}
}

vtkSmartPointer<vtkLabLight> makeDirectionalLight(
  const Vec3& direction, const Vec3& colour, double ambient, double specular)
{
  auto light = makeLight(colour, ambient, specular);
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  // vtkLight's direction is FocalPoint - Position.
  light->SetPosition(-direction[0], -direction[1], -direction[2]);
  light->SetFocalPoint(0, 0, 0);
  return light;
}

vtkSmartPointer<vtkLabLight> makePointLight(
  const Vec3& position, const Attenuation& attenuation, const Vec3& colour, double ambient, double specular)
{
  auto light = makeLight(colour, ambient, specular);
  light->SetLightTypeToSceneLight();
  light->SetPositional(true);
  light->SetConeAngle(180); // >= 90: shines in all directions
  light->SetPosition(position.data());
  light->SetAttenuationValues(attenuation.constant, attenuation.linear, attenuation.quadratic);
  return light;
}

vtkSmartPointer<vtkLabLight> makeHeadlight(const Vec3& colour, double ambient, double specular)
{
  auto light = makeLight(colour, ambient, specular);
  light->SetLightTypeToHeadlight();
  light->SetPositional(false);
  return light;
}
}
