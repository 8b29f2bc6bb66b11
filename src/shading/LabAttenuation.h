// Point-light attenuation 1 / (Kc + Kl*d + Kq*d^2) and the lab's presets by range.
#ifndef LabAttenuation_h
#define LabAttenuation_h

#include "LabLightParameters.h" // Attenuation

#include <array>

namespace lablight
{
/// One row of the preset table: the distance a light should reach, and its coefficients.
struct AttenuationPreset
{
  double range;
  Attenuation attenuation;
};

/// The twelve rows, shortest range first.
const std::array<AttenuationPreset, 12>& attenuationPresets();

struct AttenuationChoice
{
  AttenuationPreset preset;
  bool beyondTable = false; // the range asked for exceeds the last row, which was taken
};

/// The first row whose range is at least `range`; above the last row, the last row.
AttenuationChoice attenuationForRange(double range);
}

#endif
