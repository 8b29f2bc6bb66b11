#include "LabCutouts.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkTexture.h>

#include <map>
#include <mutex>
#include <utility>

namespace
{
// Alpha 127/255 and below is under 0.5, and so is any texel filtered from it; 128 and above
// never is.
bool hasCutoutTexels(vtkDataArray* colours)
{
  const int alpha = colours->GetNumberOfComponents() - 1;
  const vtkIdType count = colours->GetNumberOfTuples();
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (colours->GetComponent(i, alpha) < 128)
    {
      return true;
    }
  }
  return false;
}
}

bool lablight::mayCutOut(vtkTexture* texture)
{
  vtkImageData* image = texture ? texture->GetInput() : nullptr;
  vtkDataArray* colours = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!colours || colours->GetDataType() != VTK_UNSIGNED_CHAR || texture->GetColorMode() == VTK_COLOR_MODE_MAP_SCALARS)
  {
    return texture != nullptr; // not read yet, or its colours come from a lookup table
  }
  if (colours->GetNumberOfComponents() % 2 == 1)
  {
    return false; // luminance or RGB: alpha 1
  }
  static std::mutex mutex;
  static std::map<vtkDataArray*, std::pair<vtkMTimeType, bool>> scanned; // a new array has a new time
  std::lock_guard<std::mutex> lock(mutex);
  auto& [time, cuts] = scanned[colours];
  if (time != colours->GetMTime())
  {
    time = colours->GetMTime();
    cuts = hasCutoutTexels(colours);
  }
  return cuts;
}
