#include "LabReference.h"

#include "LabDifferenceImage.h"
#include "LabImageFile.h"

#include <vtkImageExtractComponents.h>
#include <vtkNew.h>

#include <filesystem>

namespace lablight
{
namespace
{
std::string sizesDiffer(vtkImageData* render, int width, int height)
{
  int have[3];
  render->GetDimensions(have);
  return "the render is " + std::to_string(have[0]) + "x" + std::to_string(have[1]) + ", the baseline " +
    std::to_string(width) + "x" + std::to_string(height);
}

vtkSmartPointer<vtkImageData> asRgb(vtkImageData* image)
{
  vtkNew<vtkImageExtractComponents> rgb;
  rgb->SetInputData(image);
  if (image->GetNumberOfScalarComponents() >= 3)
  {
    rgb->SetComponents(0, 1, 2);
  }
  else
  {
    rgb->SetComponents(0, 0, 0);
  }
  rgb->Update();
  return rgb->GetOutput();
}
}

ReferenceComparison compareImages(vtkImageData* render, vtkImageData* baseline, const ReferenceSettings& settings)
{
  ReferenceComparison result;
  int have[3];
  int want[3];
  render->GetDimensions(have);
  baseline->GetDimensions(want);
  if (have[0] != want[0] || have[1] != want[1])
  {
    result.problem = sizesDiffer(render, want[0], want[1]);
    return result;
  }
  const vtkSmartPointer<vtkImageData> a = asRgb(render);
  const vtkSmartPointer<vtkImageData> b = asRgb(baseline);
  result.error = metricScore(settings.metric, a, b, settings.tolerance);
  result.matches = result.error <= settings.threshold;
  result.difference = differenceHeatMap(a, b);
  return result;
}

ReferenceComparison compareWithReference(
  vtkImageData* render, const std::string& baseline, const ReferenceSettings& settings)
{
  ReferenceComparison result;
  std::error_code error;
  if (!std::filesystem::exists(baseline, error))
  {
    result.baselineMissing = true;
    return result;
  }
  if (sniffImageFormat(baseline) != ImageFormat::Png)
  {
    result.unreadable = true;
    result.problem = baseline + ": not a PNG that can be read";
    return result;
  }
  int have[3];
  render->GetDimensions(have);
  // A baseline larger than the render cannot match: its header is enough to say so.
  const DecodedImage decoded = decodePng(baseline, std::int64_t(have[0]) * have[1]);
  if (decoded.tooLarge)
  {
    result.problem = sizesDiffer(render, decoded.width, decoded.height);
    return result;
  }
  if (!decoded.image)
  {
    result.unreadable = true;
    result.problem = baseline + ": " + decoded.problem;
    return result;
  }
  return compareImages(render, decoded.image, settings);
}
}
