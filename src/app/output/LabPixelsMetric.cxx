// The pixels metric: how many pixels changed visibly, whatever the size of the change.
#include "LabMetrics.h"

#include <vtkImageData.h>

namespace lablight
{
double pixelsScore(vtkImageData* render, vtkImageData* baseline, int tolerance)
{
  int size[3];
  render->GetDimensions(size);
  const long long pixels = static_cast<long long>(size[0]) * size[1];
  const auto* a = static_cast<const unsigned char*>(render->GetScalarPointer());
  const auto* b = static_cast<const unsigned char*>(baseline->GetScalarPointer());
  long long over = 0;
  for (long long i = 0; i < pixels * 3; i += 3)
  {
    over += largestChannelDifference(a + i, b + i) > tolerance;
  }
  return double(over) / double(pixels);
}
}
