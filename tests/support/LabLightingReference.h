// The lab's lighting contract (shared/lab8-lighting.md) on the CPU, in eye space.
// Twin: shaders/LabLightingDec.glsl and LabLightingImpl.glsl compute it on the GPU.
#ifndef LabLightingReference_h
#define LabLightingReference_h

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

struct DirectionalLight
{
  glm::dvec3 direction; // eye space, the way the light travels
  glm::dvec3 colour{ 1.0 };
  double ambient = 0.2;
  double specular = 0.5;
};

struct PointLight
{
  glm::dvec3 position;                     // eye space
  glm::dvec3 attenuation{ 1.0, 0.0, 0.0 }; // Kc, Kl, Kq
  glm::dvec3 colour{ 1.0 };
  double ambient = 0.2;
  double specular = 0.5;
};

struct Lights
{
  std::vector<DirectionalLight> directional;
  std::vector<PointLight> point;
};

/// The colour of a fragment at eye-space point p with unit normal n, each channel in [0, 1].
glm::dvec3 shade(const glm::dvec3& p, const glm::dvec3& n, const Material& material, const Lights& lights, Model model);
}

#endif
