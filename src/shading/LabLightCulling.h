// How much a point light can change a pixel: the culling bound of README's "Many lights".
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
};

/// What all the lights left out at a pixel may add up to: half a step of 8-bit output,
/// 0.5/255; in sRGB also divided by 12.92, the steepest slope of the encoding, as the shader
/// lights in linear terms.
double cullingThreshold(const CullingBound& bound);

/// The most a light can add to a colour channel where its attenuation is 1: C_max * (a + 1 + s)
/// * materialMax, with C_max and materialMax decoded in sRGB (N.L, k and the maps at 1).
double peakContribution(const LightParameters& light, const CullingBound& bound);

/// The most it can add at distance d: peakContribution * att(d).
double maxContribution(const LightParameters& light, double d, const CullingBound& bound);
}

#endif
