// Checkerboard textures made in code for the lighting tests, and their texels on the CPU.
#ifndef LabCheckerTexture_h
#define LabCheckerTexture_h

#include <vtkSmartPointer.h>

#include <glm/glm.hpp>

#include <cstdint>

class vtkTexture;

namespace labtest
{
struct Checker
{
  int cells = 8;    // cells per side, one texel each
  glm::u8vec3 even; // colour of the cell (0, 0), a texel of 8-bit channels
  glm::u8vec3 odd;
  std::uint8_t evenAlpha = 255; // below 255 in either: an RGBA texture
  std::uint8_t oddAlpha = 255;

  /// The texel at texture coordinates (u, v), as the GPU reads it with nearest filtering.
  glm::dvec3 texel(const glm::dvec2& uv) const;
  /// Whether (u, v) is within `margin` texels of a cell border, where filtering may pick either.
  bool nearBorder(const glm::dvec2& uv, double margin) const;
};

/// The checker as a vtkTexture with nearest filtering and clamped edges.
vtkSmartPointer<vtkTexture> makeCheckerTexture(const Checker& checker);
}

#endif
