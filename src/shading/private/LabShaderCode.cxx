#include "LabShaderCode.h"

#include "LabLightingDec.h"
#include "LabLightingImpl.h"
#include "LabLights.h"

#include <vtkActor.h>
#include <vtkProperty.h>

#include <algorithm>

namespace lablight
{
std::string lightingDeclarations(ShadingModel model, const LabMaps& maps, int directionalLights, int pointLights)
{
  std::string code = "#define LAB_MAX_DIR_LIGHTS " + std::to_string(maxDirectionalLights) +
    "\n#define LAB_MAX_POINT_LIGHTS " + std::to_string(maxPointLights) + "\n#define LAB_DIR_LIGHTS " +
    std::to_string(directionalLights) + "\n#define LAB_POINT_LIGHTS " + std::to_string(pointLights) +
    "\n#define LAB_PHONG " + (model == ShadingModel::Phong ? "1" : "0") + "\n";
  if (!maps.diffuse.empty())
  {
    code += "#define LAB_DIFFUSE_MAP " + maps.diffuse + "\n";
  }
  if (!maps.specular.empty())
  {
    code += "#define LAB_SPECULAR_MAP " + maps.specular + "\n";
  }
  return code + LabLightingDec;
}

LabMaps labMapsOf(const std::vector<std::string>& samplers)
{
  const auto has = [&samplers](const char* name)
  { return std::find(samplers.begin(), samplers.end(), name) != samplers.end(); };
  LabMaps maps;
  maps.diffuse = has("diffuseTexture") ? "diffuseTexture" : has("actortexture") ? "actortexture" : "";
  maps.specular = has("specularTexture") ? "specularTexture" : "";
  return maps;
}

LabMaps labMapsOf(vtkActor* actor, int textureCoordinateComponents, bool* ignored)
{
  std::vector<std::string> samplers;
  if (actor->GetTexture())
  {
    samplers.push_back("actortexture"); // the name VTK's mapper gives the actor's texture
  }
  for (const auto& texture : actor->GetProperty()->GetAllTextures())
  {
    samplers.push_back(texture.first);
  }
  const LabMaps maps = labMapsOf(samplers);
  const bool dropped = textureCoordinateComponents != 2 && (!maps.diffuse.empty() || !maps.specular.empty());
  if (ignored)
  {
    *ignored = dropped;
  }
  return dropped ? LabMaps{} : maps;
}

std::string lightingImplementation()
{
  return LabLightingImpl;
}
}
