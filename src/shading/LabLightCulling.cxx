#include "LabLightCulling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lablight
{
namespace
{
// The shader's labDecode of one value.
double decoded(double c, ColorSpace space)
{
  if (space == ColorSpace::Linear)
  {
    return c;
  }
  return c < 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// C_max * (a + 1 + s) * materialMax: the light's contribution at att = 1.
double peak(const LightParameters& light, const CullingBound& bound)
{
  const double colour = decoded(*std::max_element(light.colour.begin(), light.colour.end()), bound.space);
  return colour * (light.ambient + 1.0 + light.specular) * decoded(std::max(bound.materialMax, 1.0), bound.space);
}
}

double cullingThreshold(const CullingBound& bound)
{
  const double share = 0.5 / 255.0 / std::max(bound.culledLights, 1);
  return bound.space == ColorSpace::SRGB ? share / 12.92 : share;
}

double maxContribution(const LightParameters& light, double d, const CullingBound& bound)
{
  const Attenuation& k = light.attenuation;
  return peak(light, bound) / (k.constant + k.linear * d + k.quadratic * d * d);
}

double cullingRadius(const LightParameters& light, const CullingBound& bound)
{
  const Attenuation& k = light.attenuation;
  // Beyond the radius Kc + Kl d + Kq d^2 > peak / threshold.
  const double excess = peak(light, bound) / cullingThreshold(bound) - k.constant;
  if (excess <= 0)
  {
    return 0.0;
  }
  if (k.linear <= 0 && k.quadratic <= 0)
  {
    return std::numeric_limits<double>::infinity();
  }
  // The positive root of Kq d^2 + Kl d - excess, in the form that holds for Kq = 0 too.
  return 2.0 * excess / (k.linear + std::sqrt(k.linear * k.linear + 4.0 * k.quadratic * excess));
}
}
