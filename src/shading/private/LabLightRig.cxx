#include "LabLightRig.h"

#include "LabLights.h"
#include "vtkLabShadowMaps.h"

#include <vtkCamera.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <atomic>
#include <string>

namespace lablight
{
namespace
{
void warnOnce(std::atomic<bool>& warned, const std::string& line)
{
  if (!warned.exchange(true))
  {
    vtkGenericWarningMacro(<< line);
  }
}

Vec3 transformed(vtkMatrix4x4* view, const double p[3], double w)
{
  Vec3 out;
  for (int r = 0; r < 3; ++r)
  {
    out[r] = view->GetElement(r, 0) * p[0] + view->GetElement(r, 1) * p[1] + view->GetElement(r, 2) * p[2] +
      view->GetElement(r, 3) * w;
  }
  return out;
}

Vec3 colourOf(vtkLight* light)
{
  const double* c = light->GetDiffuseColor();
  const double i = light->GetIntensity();
  return { i * c[0], i * c[1], i * c[2] };
}

// How many of the renderer's lights that are on have no ambient strength of their own.
int plainLightsOn(vtkLightCollection* lights)
{
  int count = 0;
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    count += light->GetSwitch() && !vtkLabLight::HasOwnAmbientStrength(light) ? 1 : 0;
  }
  return count;
}
}

std::vector<int> LightRig::shadowMapsOf() const
{
  std::vector<int> maps;
  for (const auto* lights : { &this->directional, &this->point, &this->spot })
  {
    for (size_t i = 0; i < lights->size(); ++i)
    {
      if (lights != &this->point || int(i) < this->unrolledPointLights())
      {
        maps.push_back((*lights)[i].shadowMap);
      }
    }
  }
  return maps;
}

int LightRig::gridShadowMaps() const
{
  if (this->unrolledPointLights() >= 0)
  {
    return 0;
  }
  return int(std::count_if(
    this->point.begin(), this->point.end(), [](const LightParameters& light) { return light.shadowMap >= 0; }));
}

namespace
{
// The renderer's lights seen through `view` (world to the space they are wanted in).
LightRig lightsThrough(vtkRenderer* renderer, vtkMatrix4x4* view)
{
  static std::atomic<bool> tooManyDirectional{ false };
  static std::atomic<bool> tooManyPoint{ false };
  static std::atomic<bool> tooManySpot{ false };
  static std::atomic<bool> tooManyShadowed{ false };

  LightRig rig;
  // Each light kept gets the next shadow map if it casts shadows.
  const auto shadowed = [&rig](vtkLight* light, LightParameters& kept)
  {
    auto* lab = vtkLabLight::SafeDownCast(light);
    kept.shadows = lab && lab->GetShadows();
    if (kept.shadows && rig.shadowMaps == maxShadowedLights)
    {
      warnOnce(tooManyShadowed,
        "lab shading: more lights with shadows than " + std::to_string(maxShadowedLights) +
          "; only the first ones cast them");
    }
    else if (kept.shadows)
    {
      kept.shadowMap = rig.shadowMaps++;
    }
  };
  vtkLightCollection* lights = renderer->GetLights();
  const int plain = plainLightsOn(lights);
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  for (int slot = 0; vtkLight* light = lights->GetNextLight(it); ++slot)
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    double position[3];
    light->GetTransformedPosition(position);
    const double ambient = vtkLabLight::AmbientStrengthOf(light) / (vtkLabLight::HasOwnAmbientStrength(light) ? 1 : plain);
    const double specular = vtkLabLight::SpecularStrengthOf(light);
    if (!light->GetPositional())
    {
      if (int(rig.directional.size()) == maxDirectionalLights)
      {
        warnOnce(tooManyDirectional,
          "lab shading: more directional lights than the shader's " + std::to_string(maxDirectionalLights) +
            "; only the first ones are used");
        continue;
      }
      double focal[3];
      light->GetTransformedFocalPoint(focal);
      const double direction[3] = { focal[0] - position[0], focal[1] - position[1], focal[2] - position[2] };
      rig.directional.push_back(
        directionalLight(transformed(view, direction, 0.0), colourOf(light), ambient, specular));
      shadowed(light, rig.directional.back());
      rig.directionalSlots.push_back(slot);
    }
    else
    {
      const bool spot = light->GetConeAngle() < 90.0;
      auto& lights = spot ? rig.spot : rig.point;
      const int most = spot ? maxSpotLights : maxPointLights;
      if (int(lights.size()) == most)
      {
        warnOnce(spot ? tooManySpot : tooManyPoint,
          std::string("lab shading: more ") + (spot ? "spot" : "point") + " lights than the shader's " +
            std::to_string(most) + "; only the first ones are used");
        continue;
      }
      const double* att = light->GetAttenuationValues();
      LightParameters eye =
        pointLight(transformed(view, position, 1.0), { att[0], att[1], att[2] }, colourOf(light), ambient, specular);
      if (spot)
      {
        double focal[3];
        light->GetTransformedFocalPoint(focal);
        const double axis[3] = { focal[0] - position[0], focal[1] - position[1], focal[2] - position[2] };
        eye = spotLight(eye.position, transformed(view, axis, 0.0), vtkLabLight::InnerConeAngleOf(light),
          light->GetConeAngle(), eye.attenuation, eye.colour, ambient, specular);
        rig.spotSlots.push_back(slot);
      }
      shadowed(light, eye);
      lights.push_back(eye);
    }
  }
  rig.shadowRadius = rig.shadowMaps > 0 ? vtkLabShadowMaps::Of(renderer)->GetSettings().kernel / 2 : 0;
  return rig;
}
}

LightRig eyeSpaceLights(vtkRenderer* renderer)
{
  // Headlights and camera lights were moved to follow the camera before the props render,
  // so every light's transformed position is in world space here.
  return lightsThrough(renderer, renderer->GetActiveCamera()->GetModelViewTransformMatrix());
}

LightRig worldSpaceLights(vtkRenderer* renderer)
{
  vtkNew<vtkMatrix4x4> identity;
  return lightsThrough(renderer, identity);
}
}
