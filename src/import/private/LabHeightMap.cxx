#include "LabHeightMap.h"

#include <vtkImageData.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lablight::obj
{
vtkSmartPointer<vtkImageData> normalMapOfHeights(vtkImageData* heights, double bumpMultiplier)
{
  int size[3];
  heights->GetDimensions(size);
  const int width = size[0], height = size[1];
  const int channels = heights->GetNumberOfScalarComponents();
  const auto* in = static_cast<const std::uint8_t*>(heights->GetScalarPointer());
  const auto h = [&](int x, int y)
  {
    x = std::clamp(x, 0, width - 1);
    y = std::clamp(y, 0, height - 1);
    return in[(size_t(y) * width + x) * channels] / 255.0;
  };
  auto normals = vtkSmartPointer<vtkImageData>::New();
  normals->SetDimensions(width, height, 1);
  normals->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<std::uint8_t*>(normals->GetScalarPointer());
  for (int y = 0; y < height; ++y) // row 0 is v = 0, as in VTK's images
  {
    for (int x = 0; x < width; ++x, out += 3)
    {
      const double du = (h(x + 1, y) - h(x - 1, y)) / (std::min(x + 1, width - 1) - std::max(x - 1, 0) + 1e-300);
      const double dv = (h(x, y + 1) - h(x, y - 1)) / (std::min(y + 1, height - 1) - std::max(y - 1, 0) + 1e-300);
      double n[3] = { -bumpMultiplier * du, -bumpMultiplier * dv, 1.0 };
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int c = 0; c < 3; ++c)
      {
        out[c] = std::uint8_t(std::lround((n[c] / length + 1) / 2 * 255));
      }
    }
  }
  return normals;
}
}
