// The colour space the lab's lighting works in (lab8-lighting.md, "Colour space").
#ifndef LabColorSpace_h
#define LabColorSpace_h

#include <optional>
#include <string_view>

namespace lablight
{
enum class ColorSpace
{
  Linear, // "linear" (the lab's own look): every value is used as written
  SRGB,   // "srgb": colours and colour maps decoded from sRGB, the result encoded to it
};

std::optional<ColorSpace> parseColorSpace(std::string_view name);
const char* colorSpaceName(ColorSpace space);
}

#endif
