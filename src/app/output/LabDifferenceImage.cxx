#include "LabDifferenceImage.h"

#include "LabMetrics.h"

#include <vtkImageData.h>

namespace lablight
{
vtkSmartPointer<vtkImageData> differenceHeatMap(vtkImageData* render, vtkImageData* baseline)
{
  auto heat = vtkSmartPointer<vtkImageData>::New();
  heat->SetDimensions(render->GetDimensions());
  heat->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  const vtkIdType pixels = render->GetNumberOfPoints();
  const auto* a = static_cast<const unsigned char*>(render->GetScalarPointer());
  const auto* b = static_cast<const unsigned char*>(baseline->GetScalarPointer());
  auto* out = static_cast<unsigned char*>(heat->GetScalarPointer());
  for (vtkIdType i = 0; i < pixels * 3; i += 3)
  {
    const int difference = largestChannelDifference(a + i, b + i);
    const double grey = 64 + (0.30 * b[i] + 0.59 * b[i + 1] + 0.11 * b[i + 2]) / 2;
    const double opacity = difference == 0 ? 0 : 0.4 + 0.6 * difference / 255.0;
    const double hot[3] = { 255, double(difference), 0 };
    for (int c = 0; c < 3; ++c)
    {
      out[i + c] = static_cast<unsigned char>((1 - opacity) * grey + opacity * hot[c] + 0.5);
    }
  }
  return heat;
}
}
