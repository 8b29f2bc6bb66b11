#include "LabLightingReference.h"

#include <algorithm>
#include <cmath>

namespace labref
{
namespace
{
glm::dvec3 glmOf(const lablight::Vec3& v)
{
  return { v[0], v[1], v[2] };
}

// One light's term before attenuation: (a + I * max(N.L, 0)) * base + I * s * k * spec, times
// C, with I the spot's cone (1 for other lights).
glm::dvec3 term(const glm::dvec3& l, const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& colour, double ambient,
  double specular, const Material& material, Model model, double cone = 1.0)
{
  const double shininess = std::clamp(material.ns, 1.0, 1000.0);
  double cosine = 0.0;
  if (model == Model::Phong)
  {
    const glm::dvec3 r = 2.0 * glm::dot(n, l) * n - l; // reflect(-L, N)
    cosine = glm::dot(r, v);
  }
  else
  {
    cosine = glm::dot(n, glm::normalize(l + v));
  }
  const double k = std::pow(std::max(cosine, 0.0), shininess);
  const double diffuse = std::max(glm::dot(n, l), 0.0);
  return colour * ((ambient + cone * diffuse) * material.base + cone * specular * k * material.spec);
}

double attenuation(const lablight::Attenuation& k, double d)
{
  return 1.0 / (k.constant + k.linear * d + k.quadratic * d * d);
}

// lab8-lighting.md, Spot light: I = clamp((theta - cos(outer)) / (cos(inner) - cos(outer)), 0, 1).
double cone(const lablight::LightParameters& light, const glm::dvec3& l)
{
  const double theta = glm::dot(-l, glm::normalize(glmOf(light.direction)));
  const double inner = std::cos(glm::radians(light.innerCone)), outer = std::cos(glm::radians(light.outerCone));
  return inner > outer ? std::clamp((theta - outer) / (inner - outer), 0.0, 1.0) : (theta >= outer ? 1.0 : 0.0);
}
}

glm::dvec3 shade(const glm::dvec3& p, const glm::dvec3& n, const Material& material, const Lights& lights, Model model)
{
  const glm::dvec3 v = glm::normalize(-p);
  glm::dvec3 colour(0.0);
  for (const lablight::LightParameters& light : lights.directional)
  {
    const glm::dvec3 l = glm::normalize(-glmOf(light.direction));
    colour += term(l, n, v, glmOf(light.colour), light.ambient, light.specular, material, model);
  }
  for (const lablight::LightParameters& light : lights.point)
  {
    const glm::dvec3 q = glmOf(light.position);
    const double d = glm::length(q - p);
    const glm::dvec3 l = (q - p) / d;
    colour += attenuation(light.attenuation, d) *
      term(l, n, v, glmOf(light.colour), light.ambient, light.specular, material, model);
  }
  for (const lablight::LightParameters& light : lights.spot)
  {
    const glm::dvec3 q = glmOf(light.position);
    const double d = glm::length(q - p);
    const glm::dvec3 l = (q - p) / d;
    colour += attenuation(light.attenuation, d) *
      term(l, n, v, glmOf(light.colour), light.ambient, light.specular, material, model, cone(light, l));
  }
  return glm::min(colour, glm::dvec3(1.0));
}
}
