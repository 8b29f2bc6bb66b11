#include "LabLightCulling.h"

#include <algorithm>
#include <cmath>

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
}

double cullingThreshold(const CullingBound& bound)
{
  return bound.space == ColorSpace::SRGB ? 0.5 / 255.0 / 12.92 : 0.5 / 255.0;
}

double peakContribution(const LightParameters& light, const CullingBound& bound)
{
  const double colour = decoded(*std::max_element(light.colour.begin(), light.colour.end()), bound.space);
  return colour * (light.ambient + 1.0 + light.specular) * decoded(std::max(bound.materialMax, 1.0), bound.space);
}

double maxContribution(const LightParameters& light, double d, const CullingBound& bound)
{
  const Attenuation& k = light.attenuation;
  return peakContribution(light, bound) / (k.constant + k.linear * d + k.quadratic * d * d);
}
}
