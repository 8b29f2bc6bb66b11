#include "LabShaderCode.h"
#include "LabCutouts.h"

#include "LabLightingDec.h"
#include "LabLightingImpl.h"
#include "LabLights.h"
#include "vtkLabShading.h"

#include <vtkActor.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkProperty.h>
#include <vtkShaderProgram.h>
#include <vtkTexture.h>
#include <vtkTransform.h>
#include <vtkVersionMacros.h>

#include <algorithm>
#include <cmath>

namespace lablight
{
namespace
{
// The texts of VTK's vtkOpenGLPolyDataMapper, vtkShadowMapPass and vtkLightingMapPass that the
// lab replaces, each with the text of VTK's that says a shader has its feature
// (LabReplacementChecks.h). VTK 9.1 and 9.3 write them alike but for the edges.
const char* const vtkLitColour = "gl_FragData[0] = vec4(ambientColor + diffuse + specular, opacity);";
const char* const vtkLitSignal = "vec3 specular = "; // VTK's lit code, but PBR's
const char* const vtkUnlitColourLine = "gl_FragData[0] = vec4(ambientColor + diffuseColor, opacity);";
const char* const vtkTextureMultiply = "gl_FragData[0] = gl_FragData[0] * tcolor;";
const char* const vtkTextureSignal = "vec4 tcolor = ";
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
// VTK 9.3 weighs the edge colour by the property's edge opacity.
const char* const vtkEdgeColour = "ambientColor = mix( ambientColor, edgeColor, emix * edgeOpacity);";
const char* const vtkEdgeMix = "(emix * edgeOpacity)";
#else
const char* const vtkEdgeColour = "ambientColor = mix( ambientColor, edgeColor, emix);";
const char* const vtkEdgeMix = "emix";
#endif
const char* const vtkEdgeSignal = "uniform vec3 edgeColor;";
const char* const vtkLuminance = "gl_FragData[0] = vec4(ambientY, diffuse.x, specular.x, 1.0);";
const char* const vtkLuminanceSignal = "float ambientY";
const char* const vtkShadowSignal = "calcShadow(";
// VTK's normal-map frame (vtkOpenGLPolyDataMapper::ReplaceShaderNormal, 9.1 and 9.3 alike):
// the tangent goes from the vertex shader to the fragment shader, where B = cross(N, T).
const char* const vtkTangentInput = "in vec3 tangentMC;";
const char* const vtkTangentToEye = "tangentVCVSOutput = normalMatrix * tangentMC;";
const char* const vtkTangentVarying = "in vec3 tangentVCVSOutput;";
const char* const vtkBitangent = "vec3 bitangentVC = cross(normalVCVSOutput, tangentVC);";
const char* const vtkTangentSignal = "tangentVCVSOutput";

// What each replacement gives: what a shader loses where it misses.
const char* const declarationsFeature = "the lab's lighting code";
const char* const litFeature = "the lab's lighting";
const char* const unlitFeature = "the lab's colour where no light is on";
const char* const textureFeature = "textures lit once, not twice";
const char* const edgeFeature = "edge colours";
const char* const luminanceFeature = "the lighting-map pass's luminance";
const char* const vtkShadowFeature = "VTK's shadow-map pass's shadows";
const char* const gridFeature = "the light grid's point lights";
const char* const shadowAtlasFeature = "the lab's shadows";
const char* const bitangentFeature = "normal maps on mirrored texture coordinates";

std::string shadowFactor(int slot)
{
  return "vec2 factor" + std::to_string(slot) + " = ";
}

// Column-major, as glUniformMatrix4fv reads it.
std::array<float, 16> uniformMatrix(vtkMatrix4x4* m)
{
  std::array<float, 16> out{};
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c * 4 + r] = float(m->GetElement(r, c));
    }
  }
  return out;
}

// A map's coordinates: VTK has already applied the actor texture's transform to every
// coordinate; the map's own transform replaces it.
std::array<float, 16> mapTransform(vtkTexture* map, vtkMatrix4x4* vtkApplied)
{
  vtkNew<vtkMatrix4x4> m;
  if (vtkApplied)
  {
    vtkMatrix4x4::Invert(vtkApplied, m);
  }
  if (map && map->GetTransform())
  {
    vtkMatrix4x4::Multiply4x4(map->GetTransform()->GetMatrix(), m, m);
  }
  return uniformMatrix(m);
}

std::array<float, 3> floats(const Vec3& v)
{
  return { float(v[0]), float(v[1]), float(v[2]) };
}
}

std::string lightingDeclarations(const LabCodeSettings& settings, const LightRig& rig)
{
  const auto define = [](const char* name, const std::string& value)
  { return std::string("#define ") + name + " " + value + "\n"; };
  std::string code = define("LAB_MAX_DIR_LIGHTS", std::to_string(maxDirectionalLights)) +
    define("LAB_MAX_SPOT_LIGHTS", std::to_string(maxSpotLights)) +
    define("LAB_DIR_LIGHTS", std::to_string(rig.directional.size())) +
    define("LAB_MAX_UNROLLED_POINT_LIGHTS", std::to_string(maxUnrolledPointLights)) +
    define("LAB_UNROLLED_POINT_LIGHTS", std::to_string(rig.unrolledPointLights())) +
    define("LAB_INDEX_ROW", std::to_string(indexRow)) + define("LAB_SPOT_LIGHTS", std::to_string(rig.spot.size())) +
    define("LAB_PHONG", settings.model == ShadingModel::Phong ? "1" : "0") +
    define("LAB_SRGB", settings.colorSpace == ColorSpace::SRGB ? "1" : "0") +
    define("LAB_LINEAR_FACTORS", settings.linearFactors ? "1" : "0") +
    define("LAB_DECLARE_UNIFORMS", settings.declareUniforms ? "1" : "0") +
    define("LAB_SHADOWS", std::to_string(rig.shadowMaps)) +
    define("LAB_SHADOW_RADIUS", std::to_string(rig.shadowRadius)) +
    define("LAB_GRID_SHADOWS", std::to_string(rig.gridShadowMaps())) +
    define("LAB_MAX_SHADOWS", std::to_string(maxShadowedLights)) +
    define("LAB_MAX_SHADOW_TILES", std::to_string(maxShadowTiles));
  // Each light's shadow map, -1 none: constants, so that a light without one costs nothing.
  const auto shadowMaps = [](const char* name, const char* size, const std::vector<LightParameters>& lights, int count)
  {
    std::string values;
    for (int i = 0; i < count; ++i)
    {
      values += (i ? ", " : "") + std::to_string(i < int(lights.size()) ? lights[i].shadowMap : -1);
    }
    return std::string("const int ") + name + "[" + size + "] = int[" + size + "](" + values + ");\n";
  };
  code += shadowMaps("labDirShadow", "LAB_MAX_DIR_LIGHTS", rig.directional, maxDirectionalLights) +
    shadowMaps("labPointShadow", "LAB_MAX_UNROLLED_POINT_LIGHTS",
      rig.unrolledPointLights() < 0 ? std::vector<LightParameters>{} : rig.point, maxUnrolledPointLights) +
    shadowMaps("labSpotShadow", "LAB_MAX_SPOT_LIGHTS", rig.spot, maxSpotLights);
  // A call for each light, its index a constant (LabLightingDec.glsl's labDirLight).
  const auto calls = [](const char* name, const char* function, const char* lit, int count)
  {
    std::string list;
    for (int i = 0; i < count; ++i)
    {
      const std::string index = std::to_string(i);
      list += std::string(" ") + function + "(" + index + (*lit ? std::string(", ") + lit + "[" + index + "]" : "") +
        ", labTerms, labP, labN, labV, labN_s);";
    }
    return std::string("#define ") + name + list + "\n";
  };
  code += calls("LAB_DIR_LIGHT_CALLS", "labDirLight", "labDirLit", int(rig.directional.size())) +
    calls("LAB_POINT_LIGHT_CALLS", "labPointLight", "", std::max(rig.unrolledPointLights(), 0)) +
    calls("LAB_SPOT_LIGHT_CALLS", "labSpotLight", "labSpotLit", int(rig.spot.size()));
  const LabMaps& maps = settings.maps;
  for (const auto& [name, sampler] :
    { std::pair{ "LAB_DIFFUSE_MAP", &maps.diffuse }, std::pair{ "LAB_SPECULAR_MAP", &maps.specular },
      std::pair{ "LAB_EMISSIVE_MAP", &maps.emissive }, std::pair{ "LAB_ALPHA_MAP", &maps.alpha } })
  {
    code += sampler->empty() ? "" : define(name, *sampler);
  }
  code += maps.cutout ? define("LAB_CUTOUT", "1") : "";
  return code + LabLightingDec + "//VTK::Light::Dec\n";
}

Replacement declarationsReplacement(const LabCodeSettings& settings, const LightRig& rig)
{
  return { declarationsFeature, "", "//VTK::Light::Dec", lightingDeclarations(settings, rig) };
}

std::vector<Replacement> labReplacements(const LightRig& rig)
{
  // Each directional and spot light's share from the shadow-map pass, where it made one.
  std::string implementation = "\n#define LAB_LIT 1\n  float labDirLit[LAB_MAX_DIR_LIGHTS];\n"
                               "  float labSpotLit[LAB_MAX_SPOT_LIGHTS];\n";
  std::vector<Replacement> replacements;
  const auto shadowed = [&](const char* array, const std::vector<int>& slots)
  {
    for (size_t i = 0; i < slots.size(); ++i)
    {
      const std::string slot = std::to_string(slots[i]);
      const std::string light = std::string(array) + "[" + std::to_string(i) + "]";
      implementation +=
        "  " + light + " = 1.0;\n#ifdef LAB_SHADOW_" + slot + "\n  " + light + " = factor" + slot + ".r;\n#endif\n";
      replacements.push_back({ vtkShadowFeature, vtkShadowSignal, shadowFactor(slots[i]),
        "\n#define LAB_SHADOW_" + slot + " 1\n" + shadowFactor(slots[i]) });
    }
  };
  shadowed("labDirLit", rig.directionalSlots);
  shadowed("labSpotLit", rig.spotSlots);
  replacements.push_back({ litFeature, vtkLitSignal, vtkLitColour, implementation + LabLightingImpl });
  replacements.push_back({ textureFeature, vtkTextureSignal, vtkTextureMultiply,
    std::string("\n#ifndef LAB_LIT\n") + vtkTextureMultiply + "\n#endif\n" });
  replacements.push_back({ edgeFeature, vtkEdgeSignal, vtkEdgeColour,
    std::string(vtkEdgeColour) + "\n#define LAB_EDGE_COLOUR 1\n#define LAB_EDGE_MIX " + vtkEdgeMix + "\n" });
  // Each point's bitangent sign, passed on by the vertex shader (bitangentSignReplacements).
  const std::string sign = std::string(bitangentSignAttribute) + "VSOutput";
  replacements.push_back(
    { bitangentFeature, vtkTangentSignal, vtkTangentVarying, std::string(vtkTangentVarying) + "\nin float " + sign + ";" });
  replacements.push_back({ bitangentFeature, vtkTangentSignal, vtkBitangent,
    "vec3 bitangentVC = labBitangent(normalVCVSOutput, tangentVC, " + sign + ");" });
  // vtkLightingMapPass's luminance: the lights' ambient (its luminance), diffuse and specular sums.
  replacements.push_back({ luminanceFeature, vtkLuminanceSignal, vtkLuminance,
    "gl_FragData[0] = vec4(dot(vec3(0.2126, 0.7152, 0.0722), labTerms.ambient), labTerms.diffuse.x, "
    "labTerms.specular.x, 1.0);" });
  return replacements;
}

std::vector<Replacement> bitangentSignReplacements()
{
  const std::string sign = bitangentSignAttribute;
  return { { bitangentFeature, vtkTangentSignal, vtkTangentInput,
             std::string(vtkTangentInput) + "\nin float " + sign + ";\nout float " + sign + "VSOutput;" },
    { bitangentFeature, vtkTangentSignal, vtkTangentToEye,
      std::string(vtkTangentToEye) + "\n  " + sign + "VSOutput = " + sign + ";" } };
}

std::vector<Replacement> gridSamplerDeclarations()
{
  std::vector<Replacement> replacements;
  for (const char* name : { "labPointLights", "labTileLists", "labTileIndices" })
  {
    replacements.push_back({ gridFeature, "", std::string("uniform int ") + name + ";",
      std::string("uniform sampler2D ") + name + ";" });
  }
  replacements.push_back(
    { shadowAtlasFeature, "", "uniform int labShadowAtlas;", "uniform sampler2DShadow labShadowAtlas;" });
  return replacements;
}

Replacement noLightReplacement(const LabMaps& maps)
{
  // VTK declares no normal then; the emission needs none.
  std::string glow = "labDecodeFactor(labEmission)";
  if (!maps.emissive.empty())
  {
    glow += " * labDecode(texture(LAB_EMISSIVE_MAP, labMapCoordinate(labEmissiveTransform, tcoordVCVSOutput)).rgb)";
  }
  return { unlitFeature, "", vtkUnlitColourLine,
    "gl_FragData[0] = ambientIntensity == 1.0 && diffuseIntensity == 0.0 ? vec4(ambientColor, opacity) : "
    "vec4(labEncode(min(" +
      glow + ", vec3(1.0))), opacity);" };
}

std::vector<std::string> replacementFeatures()
{
  return { declarationsFeature, litFeature, unlitFeature, textureFeature, edgeFeature, luminanceFeature,
    vtkShadowFeature, gridFeature, shadowAtlasFeature, bitangentFeature };
}

bool replaceInShader(std::string& source, const std::vector<Replacement>& replacements)
{
  bool lab = false;
  for (const auto& r : replacements)
  {
    const bool colour = r.feature == litFeature || r.feature == unlitFeature;
    lab = vtkShaderProgram::Substitute(source, r.vtkText, r.code, false) && colour ? true : lab;
  }
  return lab;
}

ShadowUniforms paddedShadowUniforms(ShadowUniforms shadows)
{
  shadows.matrices.resize(16 * maxShadowTiles);
  shadows.tiles.resize(4 * maxShadowTiles);
  shadows.axes.resize(3 * maxShadowTiles);
  shadows.maps.resize(4 * maxShadowedLights);
  shadows.positions.resize(3 * maxShadowedLights);
  return shadows;
}

LabUniformValues labUniformValues(vtkActor* actor, const LightRig& rig, const GridUniforms& grid)
{
  LabUniformValues v;
  v.grid = grid;
  for (const LightParameters& light : rig.directional)
  {
    v.dirDirection.push_back(floats(light.direction));
    v.dirColour.push_back(floats(light.colour));
    v.dirAmbient.push_back(float(light.ambient));
    v.dirSpecular.push_back(float(light.specular));
  }
  for (int i = 0; i < rig.unrolledPointLights(); ++i)
  {
    const LightParameters& light = rig.point[i];
    const Attenuation& k = light.attenuation;
    v.pointPosition.push_back(floats(light.position));
    v.pointColour.push_back(floats(light.colour));
    v.pointAttenuation.push_back(floats({ k.constant, k.linear, k.quadratic }));
    v.pointAmbient.push_back(float(light.ambient));
    v.pointSpecular.push_back(float(light.specular));
  }
  // Custom uniforms keep the size they were declared with: always the shader's array sizes.
  for (auto* values : { &v.dirDirection, &v.dirColour })
  {
    values->resize(maxDirectionalLights);
  }
  for (const LightParameters& light : rig.spot)
  {
    const Attenuation& k = light.attenuation;
    v.spotPosition.push_back(floats(light.position));
    v.spotDirection.push_back(floats(light.direction));
    v.spotColour.push_back(floats(light.colour));
    v.spotAttenuation.push_back(floats({ k.constant, k.linear, k.quadratic }));
    v.spotAmbient.push_back(float(light.ambient));
    v.spotSpecular.push_back(float(light.specular));
    v.spotCosInner.push_back(float(std::cos(vtkMath::RadiansFromDegrees(light.innerCone))));
    v.spotCosOuter.push_back(float(std::cos(vtkMath::RadiansFromDegrees(light.outerCone))));
  }
  for (auto* values : { &v.spotPosition, &v.spotDirection, &v.spotColour, &v.spotAttenuation })
  {
    values->resize(maxSpotLights);
  }
  for (auto* values : { &v.spotAmbient, &v.spotSpecular, &v.spotCosInner, &v.spotCosOuter })
  {
    values->resize(maxSpotLights);
  }
  for (auto* values : { &v.pointPosition, &v.pointColour, &v.pointAttenuation })
  {
    values->resize(maxUnrolledPointLights);
  }
  v.pointAmbient.resize(maxUnrolledPointLights);
  v.pointSpecular.resize(maxUnrolledPointLights);
  v.dirAmbient.resize(maxDirectionalLights);
  v.dirSpecular.resize(maxDirectionalLights);
  vtkProperty* property = actor->GetProperty();
  v.shininess = float(vtkLabShading::GetShininess(property));
  double ke[3];
  vtkLabShading::GetEmission(property, ke);
  v.emission = { float(ke[0]), float(ke[1]), float(ke[2]) };
  vtkTexture* actorTexture = actor->GetTexture();
  vtkMatrix4x4* applied =
    actorTexture && actorTexture->GetTransform() ? actorTexture->GetTransform()->GetMatrix() : nullptr;
  vtkTexture* diffuse = property->GetTexture("diffuseTexture") ? property->GetTexture("diffuseTexture") : actorTexture;
  v.diffuseTransform = mapTransform(diffuse, applied);
  v.specularTransform = mapTransform(property->GetTexture("specularTexture"), applied);
  v.emissiveTransform = mapTransform(property->GetTexture("emissiveTexture"), applied);
  v.alphaTransform = mapTransform(property->GetTexture("alphaTexture"), applied);
  return v;
}

LabMaps labMapsOf(const std::vector<std::string>& samplers)
{
  const auto has = [&samplers](const char* name)
  { return std::find(samplers.begin(), samplers.end(), name) != samplers.end(); };
  LabMaps maps;
  maps.diffuse = has("diffuseTexture") ? "diffuseTexture" : has("actortexture") ? "actortexture" : "";
  maps.specular = has("specularTexture") ? "specularTexture" : "";
  maps.emissive = has("emissiveTexture") ? "emissiveTexture" : "";
  maps.alpha = has("alphaTexture") ? "alphaTexture" : "";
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
  LabMaps maps = labMapsOf(samplers);
  vtkProperty* property = actor->GetProperty();
  vtkTexture* diffuse = property->GetTexture("diffuseTexture") ? property->GetTexture("diffuseTexture") : actor->GetTexture();
  maps.cutout = !maps.alpha.empty() || (!maps.diffuse.empty() && mayCutOut(diffuse));
  const bool dropped = textureCoordinateComponents != 2 && !maps.empty();
  if (ignored)
  {
    *ignored = dropped;
  }
  return dropped ? LabMaps{} : maps;
}
}
