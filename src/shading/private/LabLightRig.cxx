#include "LabLightRig.h"

#include "LabLights.h"

#include <vtkCamera.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>

#include <array>
#include <atomic>
#include <string>

namespace lablight
{
namespace
{
// The uniform names of every array element, made once rather than every frame.
struct LightUniformNames
{
  struct Directional
  {
    std::string direction, colour, ambientStrength, specularStrength;
  };
  struct Point
  {
    std::string position, colour, attenuation, ambientStrength, specularStrength;
  };
  std::vector<Directional> directional;
  std::vector<Point> point;

  LightUniformNames()
  {
    for (int i = 0; i < maxDirectionalLights; ++i)
    {
      const std::string name = "dirLights[" + std::to_string(i) + "].";
      directional.push_back(
        { name + "direction", name + "colour", name + "ambientStrength", name + "specularStrength" });
    }
    for (int i = 0; i < maxPointLights; ++i)
    {
      const std::string name = "pointLights[" + std::to_string(i) + "].";
      point.push_back({ name + "position", name + "colour", name + "attenuation", name + "ambientStrength",
        name + "specularStrength" });
    }
  }
};

const LightUniformNames& lightUniformNames()
{
  static const LightUniformNames names;
  return names;
}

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

// A uniform's vec3: float, as the shader reads it.
std::array<float, 3> uniform3(const Vec3& v)
{
  return { float(v[0]), float(v[1]), float(v[2]) };
}
}

LightRig eyeSpaceLights(vtkRenderer* renderer)
{
  static std::atomic<bool> tooManyDirectional{ false };
  static std::atomic<bool> tooManyPoint{ false };
  static std::atomic<bool> spotIgnored{ false };

  LightRig rig;
  // Headlights and camera lights were moved to follow the camera before the props render,
  // so every light's transformed position is in world space here.
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetModelViewTransformMatrix();
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    double position[3];
    light->GetTransformedPosition(position);
    const double ambient = vtkLabLight::AmbientStrengthOf(light);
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
    }
    else if (light->GetConeAngle() >= 90.0)
    {
      if (int(rig.point.size()) == maxPointLights)
      {
        warnOnce(tooManyPoint,
          "lab shading: more point lights than the shader's " + std::to_string(maxPointLights) +
            "; only the first ones are used");
        continue;
      }
      const double* att = light->GetAttenuationValues();
      rig.point.push_back(
        pointLight(transformed(view, position, 1.0), { att[0], att[1], att[2] }, colourOf(light), ambient, specular));
    }
    else
    {
      warnOnce(spotIgnored,
        "lab shading: spot lights (positional, cone angle < 90) are not "
        "part of the lab's model and are ignored");
    }
  }
  return rig;
}

void sendLightRig(vtkShaderProgram* program, const LightRig& rig)
{
  const LightUniformNames& names = lightUniformNames();
  for (size_t i = 0; i < rig.directional.size(); ++i)
  {
    const LightParameters& light = rig.directional[i];
    program->SetUniform3f(names.directional[i].direction.c_str(), uniform3(light.direction).data());
    program->SetUniform3f(names.directional[i].colour.c_str(), uniform3(light.colour).data());
    program->SetUniformf(names.directional[i].ambientStrength.c_str(), float(light.ambient));
    program->SetUniformf(names.directional[i].specularStrength.c_str(), float(light.specular));
  }
  for (size_t i = 0; i < rig.point.size(); ++i)
  {
    const LightParameters& light = rig.point[i];
    const Attenuation& k = light.attenuation;
    program->SetUniform3f(names.point[i].position.c_str(), uniform3(light.position).data());
    program->SetUniform3f(names.point[i].colour.c_str(), uniform3(light.colour).data());
    program->SetUniform3f(names.point[i].attenuation.c_str(), uniform3({ k.constant, k.linear, k.quadratic }).data());
    program->SetUniformf(names.point[i].ambientStrength.c_str(), float(light.ambient));
    program->SetUniformf(names.point[i].specularStrength.c_str(), float(light.specular));
  }
}
}
