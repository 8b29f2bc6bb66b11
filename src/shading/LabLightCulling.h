// How far a point light can change a pixel: the culling bound of README's "Many lights".
#ifndef LabLightCulling_h
#define LabLightCulling_h

#include "LabColorSpace.h"
#include "LabLightParameters.h"

namespace lablight
{
/// What the bound assumes of the frame.
struct CullingBound
{
  double materialMax = 1.0; // the largest Kd or Ks channel lit (maps are at most 1), at least 1
  ColorSpace space = ColorSpace::Linear;
  int culledLights = 1; // the lights that fade: they share the half step of 8-bit output
};

/// Each culled light's share of half a step of 8-bit output, 0.5/255 / culledLights, so that
/// all the contributions culled at a pixel add up to less; in sRGB also divided by 12.92,
/// the steepest slope of the encoding, and in the linear terms the shader lights in.
double cullingThreshold(const CullingBound& bound);

/// The most a light can add to a colour channel at distance d, over the contract's terms with
/// N.L, k and the maps at 1: att(d) * C_max * (a + 1 + s) * materialMax, with C_max and
/// materialMax decoded in sRGB.
double maxContribution(const LightParameters& light, double d, const CullingBound& bound);

/// The distance beyond which maxContribution stays under cullingThreshold: 0 where it never
/// reaches it, infinity where the light does not fade (Kl = Kq = 0).
double cullingRadius(const LightParameters& light, const CullingBound& bound);
}

#endif
