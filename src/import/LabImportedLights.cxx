#include "LabImportedLights.h"

#include "vtkLabLight.h"

#include <vtkLight.h>
#include <vtkMatrix4x4.h>

#include <algorithm>

namespace lablight
{
namespace
{
Vec3 placed(vtkMatrix4x4* placement, const double p[3], double w)
{
  const double in[4] = { p[0], p[1], p[2], w };
  double out[4] = { p[0], p[1], p[2], w };
  if (placement)
  {
    placement->MultiplyPoint(in, out);
  }
  return { out[0], out[1], out[2] };
}
}

std::vector<LightParameters> importedLights(const std::vector<vtkLight*>& lights, vtkMatrix4x4* placement)
{
  // The default ambient is shared as the light rig shares it among plain lights.
  const double plain = static_cast<double>(std::count_if(lights.begin(), lights.end(),
    [](vtkLight* light) { return light->GetSwitch() && !vtkLabLight::HasOwnAmbientStrength(light); }));
  std::vector<LightParameters> described;
  for (vtkLight* light : lights)
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    LightParameters lab;
    const bool scene = light->LightTypeIsSceneLight();
    double position[3];
    double focal[3];
    if (scene)
    {
      light->GetTransformedPosition(position);
      light->GetTransformedFocalPoint(focal);
    }
    else // in camera coordinates, as makeLight reads them back
    {
      light->GetPosition(position);
      light->GetFocalPoint(focal);
    }
    const double axis[3] = { focal[0] - position[0], focal[1] - position[1], focal[2] - position[2] };
    lab.followCamera = !scene;
    lab.position = scene ? placed(placement, position, 1.0) : Vec3{ position[0], position[1], position[2] };
    lab.direction = scene ? placed(placement, axis, 0.0) : Vec3{ axis[0], axis[1], axis[2] };
    if (light->LightTypeIsHeadlight())
    {
      lab.direction = { 0, 0, -1 }; // VTK's camera looks down -z in its own coordinates
    }
    const double* colour = light->GetDiffuseColor();
    const double intensity = light->GetIntensity();
    lab.colour = { intensity * colour[0], intensity * colour[1], intensity * colour[2] };
    lab.ambient = vtkLabLight::AmbientStrengthOf(light) / (vtkLabLight::HasOwnAmbientStrength(light) ? 1.0 : plain);
    lab.specular = vtkLabLight::SpecularStrengthOf(light);
    const double* k = light->GetAttenuationValues();
    lab.attenuation = { k[0], k[1], k[2] };
    if (light->GetPositional() && !light->LightTypeIsHeadlight())
    {
      lab.type = light->GetConeAngle() < 90.0 ? LightParameters::Type::Spot : LightParameters::Type::Point;
      lab.outerCone = light->GetConeAngle();
      lab.innerCone = std::min(vtkLabLight::InnerConeAngleOf(light), lab.outerCone);
    }
    described.push_back(lab);
  }
  return described;
}
}
