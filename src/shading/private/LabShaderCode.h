// The lab's GLSL (shaders/*.glsl, embedded at build time) as VTK shader replacements.
#ifndef LabShaderCode_h
#define LabShaderCode_h

#include "LabShadingModel.h"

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
};

/// The lab's maps among the sampler names VTK gives an actor's textures: the property's
/// "diffuseTexture" (else the actor's own texture, "actortexture") and "specularTexture".
LabMaps labMapsOf(const std::vector<std::string>& samplers);

/// The lab's maps of the actor (its property's textures and its own texture). Maps need 2D
/// texture coordinates: with others (`textureCoordinateComponents`) there are none, and
/// `ignored`, when given, says whether that dropped any.
LabMaps labMapsOf(vtkActor* actor, int textureCoordinateComponents, bool* ignored = nullptr);

/// The code for //VTK::Light::Dec: the light counts (compile-time, so that the shader's
/// loops unroll as VTK's own per-light code does), the model, the maps, then the functions.
std::string lightingDeclarations(ShadingModel model, const LabMaps& maps, int directionalLights, int pointLights);
/// The code for //VTK::Light::Impl.
std::string lightingImplementation();
}

#endif
