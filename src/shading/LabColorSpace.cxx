#include "LabColorSpace.h"

namespace lablight
{
std::optional<ColorSpace> parseColorSpace(std::string_view name)
{
  if (name == "linear")
  {
    return ColorSpace::Linear;
  }
  if (name == "srgb")
  {
    return ColorSpace::SRGB;
  }
  return std::nullopt;
}

const char* colorSpaceName(ColorSpace space)
{
  return space == ColorSpace::SRGB ? "srgb" : "linear";
}
}
