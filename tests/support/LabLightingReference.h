// The lab's lighting contract (shared/lab8-lighting.md) on the CPU, in eye space.
// It shares only the lights' parameter type with the library; the formula is its own.
// Twin: shaders/LabLightingDec.glsl and LabLightingImpl.glsl compute it on the GPU.
#ifndef LabLightingReference_h
#define LabLightingReference_h

#include "LabLightParameters.h"

#include <glm/glm.hpp>

#include <vector>

namespace labref
{
enum class Model
{
  BlinnPhong,
  Phong,
};

struct Material
{
  glm::dvec3 base{ 1.0 }; // Kd x diffuse texel
  glm::dvec3 spec{ 1.0 }; // Ks x specular texel
  double ns = 32.0;
};

/// The lights in eye space: the lab's parameters (a point light's own attenuation, no range).
struct Lights
{
  std::vector<lablight::LightParameters> directional;
  std::vector<lablight::LightParameters> point;
  std::vector<lablight::LightParameters> spot;
};

/// The colour of a fragment at eye-space point p with unit normal n, each channel in [0, 1].
glm::dvec3 shade(const glm::dvec3& p, const glm::dvec3& n, const Material& material, const Lights& lights, Model model);
}

#endif
