// The lab's GLSL (shaders/*.glsl, embedded at build time) as VTK shader replacements.
#ifndef LabShaderCode_h
#define LabShaderCode_h

#include "LabShadingModel.h"

#include <string>

namespace lablight
{
/// The samplers the lab's maps are read from; empty: no map (texel 1).
struct LabMaps
{
  std::string diffuse;
  std::string specular;
};

/// The code for //VTK::Light::Dec: array sizes, the model, the maps, then the functions.
std::string lightingDeclarations(ShadingModel model, const LabMaps& maps);
/// The code for //VTK::Light::Impl.
std::string lightingImplementation();
}

#endif
