// The lab's GLSL (shaders/*.glsl, embedded at build time) as VTK shader replacements.
//
// VTK writes its whole shader first, with every hook render passes and its other features
// use (SSAO, shadow maps, edges, selection, picking); the lab then replaces only VTK's final
// lit colour, so what VTK does not light (unlit actors, lines and points without normals,
// the lighting-map pass's normals) stays VTK's own.
#ifndef LabShaderCode_h
#define LabShaderCode_h

#include "LabColorSpace.h"
#include "LabLightRig.h"
#include "LabReplacementChecks.h"
#include "LabShadingModel.h"
#include "vtkLabLightGrid.h"
#include "vtkLabShadowMaps.h"

#include <array>
#include <string>
#include <vector>

class vtkActor;

namespace lablight
{
/// The samplers the lab's maps are read from; empty: no map (texel 1).
struct LabMaps
{
  std::string diffuse;
  std::string specular;
  std::string emissive;
  std::string alpha;
  bool cutout = false; // the alpha map, or the diffuse map's alpha, may fall under 0.5 (LabCutouts.h)

  bool empty() const { return diffuse.empty() && specular.empty() && emissive.empty() && alpha.empty(); }
  bool operator==(const LabMaps& o) const
  {
    return diffuse == o.diffuse && specular == o.specular && emissive == o.emissive && alpha == o.alpha &&
      cutout == o.cutout;
  }
  bool operator!=(const LabMaps& o) const { return !(*this == o); }
};

/// The lab's maps among the sampler names VTK gives an actor's textures: the property's
/// "diffuseTexture" (else the actor's own texture, "actortexture"), "specularTexture",
/// "emissiveTexture" and "alphaTexture".
LabMaps labMapsOf(const std::vector<std::string>& samplers);

/// The lab's maps of the actor (its property's textures and its own texture). Maps need 2D
/// texture coordinates: with others (`textureCoordinateComponents`) there are none, and
/// `ignored`, when given, says whether that dropped any.
LabMaps labMapsOf(vtkActor* actor, int textureCoordinateComponents, bool* ignored = nullptr);

/// What the lab's code is compiled for, besides the lights.
struct LabCodeSettings
{
  ShadingModel model = ShadingModel::BlinnPhong;
  ColorSpace colorSpace = ColorSpace::Linear;
  LabMaps maps;
  bool linearFactors = false;  // the material's colours are linear (glTF's): only texels are decoded
  bool declareUniforms = true; // false: they are VTK custom uniforms, which VTK declares
};

/// The code that goes before //VTK::Light::Dec (the tag stays for VTK): the light counts
/// (compile-time, so that the loops unroll as VTK's own per-light code does; more than
/// maxUnrolledPointLights point lights are read from the light grid's textures), the
/// settings, and the functions.
std::string lightingDeclarations(const LabCodeSettings& settings, const LightRig& rig);
/// Those declarations as the replacement of VTK's //VTK::Light::Dec, made before VTK's own.
Replacement declarationsReplacement(const LabCodeSettings& settings, const LightRig& rig);

/// The replacements that make VTK's finished fragment shader the lab's: VTK's lit colour
/// becomes the lab's, its texture multiply is skipped where the lab lit, its normal map's
/// bitangent takes the point's sign, and its edge code and the shadow-map pass's factors are
/// made known to the lab's code.
std::vector<Replacement> labReplacements(const LightRig& rig);

/// The point-data array of bitangent signs (+1, or -1 where the texture coordinates are
/// mirrored: LabLight::Import's obj::bitangentSignName), and the vertex attribute that the
/// mappers give it.
inline constexpr const char* bitangentSignArray = "BitangentSign";
inline constexpr const char* bitangentSignAttribute = "labBitangentSign";

/// The replacements in VTK's vertex shader that pass each point's bitangent sign on to the
/// fragment shader, where labReplacements turns VTK's B = cross(N, T) by it. A mapper given
/// no such array reads 0 (GL's default attribute): +1, VTK's own frame.
std::vector<Replacement> bitangentSignReplacements();

/// VTK declares custom uniforms of type int; the light grid's are samplers.
std::vector<Replacement> gridSamplerDeclarations();

/// With no light on VTK writes its unlit colour; the lab's is the emission alone (ambient
/// is per light), but for VTK's selections and vertices (ambient 1, diffuse 0), which keep
/// VTK's colour.
Replacement noLightReplacement(const LabMaps& maps);

/// The features of every replacement above (Replacement::feature).
std::vector<std::string> replacementFeatures();

/// Makes each replacement in a shader's source; returns whether the lab's colour went in.
bool replaceInShader(std::string& source, const std::vector<Replacement>& replacements);

/// The uniforms the lab's code reads besides VTK's, for one actor: the lights padded to the
/// shader's array sizes (point lights where there are few), the point lights' grid, the
/// shininess, the emission, and each map's texture-coordinate transform.
struct LabUniformValues
{
  std::vector<std::array<float, 3>> dirDirection, dirColour, pointPosition, pointColour, pointAttenuation;
  std::vector<std::array<float, 3>> spotPosition, spotDirection, spotColour, spotAttenuation;
  std::vector<float> dirAmbient, dirSpecular, pointAmbient, pointSpecular;
  std::vector<float> spotAmbient, spotSpecular, spotCosInner, spotCosOuter;
  float shininess = 32;
  std::array<float, 3> emission{};
  std::array<float, 16> diffuseTransform{}, specularTransform{}, emissiveTransform{}, alphaTransform{};
  GridUniforms grid;
};
LabUniformValues labUniformValues(vtkActor* actor, const LightRig& rig, const GridUniforms& grid);

/// The shadow maps' uniforms padded to the shader's array sizes.
ShadowUniforms paddedShadowUniforms(ShadowUniforms shadows);

/// Sets them on a vtkShaderProgram or as vtkUniforms (the same calls on both).
template <class Target>
void setLabUniforms(Target* target, const LabUniformValues& v)
{
  const auto vec3s = [target](const char* name, const std::vector<std::array<float, 3>>& values)
  { target->SetUniform3fv(name, int(values.size()), reinterpret_cast<const float(*)[3]>(values.data())); };
  vec3s("labDirDirection", v.dirDirection);
  vec3s("labDirColour", v.dirColour);
  vec3s("labPointPosition", v.pointPosition);
  vec3s("labPointColour", v.pointColour);
  vec3s("labPointAttenuation", v.pointAttenuation);
  vec3s("labSpotPosition", v.spotPosition);
  vec3s("labSpotDirection", v.spotDirection);
  vec3s("labSpotColour", v.spotColour);
  vec3s("labSpotAttenuation", v.spotAttenuation);
  const auto floats = [target](const char* name, const std::vector<float>& values)
  { target->SetUniform1fv(name, int(values.size()), values.data()); };
  floats("labDirAmbient", v.dirAmbient);
  floats("labDirSpecular", v.dirSpecular);
  floats("labPointAmbient", v.pointAmbient);
  floats("labPointSpecular", v.pointSpecular);
  floats("labSpotAmbient", v.spotAmbient);
  floats("labSpotSpecular", v.spotSpecular);
  floats("labSpotCosInner", v.spotCosInner);
  floats("labSpotCosOuter", v.spotCosOuter);
  target->SetUniformf("labShininess", v.shininess);
  std::array<float, 3> emission = v.emission;
  target->SetUniform3f("labEmission", emission.data());
  const auto matrix = [target](const char* name, std::array<float, 16> m)
  { target->SetUniformMatrix4x4(name, m.data()); };
  matrix("labDiffuseTransform", v.diffuseTransform);
  matrix("labSpecularTransform", v.specularTransform);
  matrix("labEmissiveTransform", v.emissiveTransform);
  matrix("labAlphaTransform", v.alphaTransform);
  target->SetUniformi("labPointLights", v.grid.pointLights);
  target->SetUniformi("labTileLists", v.grid.tileLists);
  target->SetUniformi("labTileIndices", v.grid.tileIndices);
  matrix("labProjection", v.grid.projection);
  std::array<float, 2> scale = v.grid.tileScale, slicing = v.grid.slicing;
  std::array<float, 3> count = v.grid.tileCount;
  target->SetUniform2f("labTileScale", scale.data());
  target->SetUniform3f("labTileCount", count.data());
  target->SetUniform2f("labSlicing", slicing.data());
}

/// Sets the shadow maps' uniforms (paddedShadowUniforms) the same way.
template <class Target>
void setShadowUniforms(Target* target, const ShadowUniforms& s)
{
  target->SetUniformi("labShadowAtlas", s.atlas);
  target->SetUniformMatrix4x4v("labShadowMatrix", maxShadowTiles, const_cast<float*>(s.matrices.data()));
  target->SetUniform4fv("labShadowTile", maxShadowTiles, reinterpret_cast<const float(*)[4]>(s.tiles.data()));
  target->SetUniform3fv("labShadowAxis", maxShadowTiles, reinterpret_cast<const float(*)[3]>(s.axes.data()));
  target->SetUniform4fv("labShadowMap", maxShadowedLights, reinterpret_cast<const float(*)[4]>(s.maps.data()));
  target->SetUniform3fv("labShadowPosition", maxShadowedLights, reinterpret_cast<const float(*)[3]>(s.positions.data()));
  std::array<float, 9> eyeToWorld = s.eyeToWorld;
  target->SetUniformMatrix3x3("labEyeToWorld", eyeToWorld.data());
  std::array<float, 2> texel = s.texel;
  target->SetUniform2f("labShadowTexel", texel.data());
}
}

#endif
