#include "LabShaderCode.h"

#include "LabLightRig.h"
#include "LabLightingDec.h"
#include "LabLightingImpl.h"

namespace lablight
{
std::string lightingDeclarations(
  ShadingModel model, const LabMaps& maps, int directionalLights, int pointLights)
{
  std::string code = "#define LAB_MAX_DIR_LIGHTS " + std::to_string(maxDirectionalLights) +
    "\n#define LAB_MAX_POINT_LIGHTS " + std::to_string(maxPointLights) +
    "\n#define LAB_DIR_LIGHTS " + std::to_string(directionalLights) +
    "\n#define LAB_POINT_LIGHTS " + std::to_string(pointLights) +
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

std::string lightingImplementation()
{
  return LabLightingImpl;
}
}
