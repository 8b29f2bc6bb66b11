#include "LabCheckerTexture.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkTexture.h>

#include <cmath>

namespace labtest
{
glm::dvec3 Checker::texel(const glm::dvec2& uv) const
{
  const int i = std::min(cells - 1, std::max(0, int(std::floor(uv.x * cells))));
  const int j = std::min(cells - 1, std::max(0, int(std::floor(uv.y * cells))));
  return glm::dvec3((i + j) % 2 ? odd : even) / 255.0;
}

bool Checker::nearBorder(const glm::dvec2& uv, double margin) const
{
  auto near = [&](double t)
  {
    const double cell = t * cells;
    return std::abs(cell - std::round(cell)) < margin;
  };
  return near(uv.x) || near(uv.y);
}

vtkSmartPointer<vtkTexture> makeCheckerTexture(const Checker& checker)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(checker.cells, checker.cells, 1);
  const bool alpha = checker.evenAlpha < 255 || checker.oddAlpha < 255;
  image->AllocateScalars(VTK_UNSIGNED_CHAR, alpha ? 4 : 3);
  for (int j = 0; j < checker.cells; ++j) // image row 0 is at texture coordinate v = 0
  {
    for (int i = 0; i < checker.cells; ++i)
    {
      const glm::u8vec3 colour = (i + j) % 2 ? checker.odd : checker.even;
      auto* p = static_cast<unsigned char*>(image->GetScalarPointer(i, j, 0));
      p[0] = colour.r;
      p[1] = colour.g;
      p[2] = colour.b;
      if (alpha)
      {
        p[3] = (i + j) % 2 ? checker.oddAlpha : checker.evenAlpha;
      }
    }
  }
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOff();
  texture->RepeatOff();
  texture->EdgeClampOn();
  return texture;
}
}
