#include "LabReference.h"

#include "LabImageFile.h"

#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkNew.h>

#include <filesystem>

namespace lablight
{
ReferenceComparison compareWithReference(vtkImageData* render, const std::string& baseline, double threshold)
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
  const auto sizesDiffer = [&](int width, int height)
  {
    result.problem = "the render is " + std::to_string(have[0]) + "x" + std::to_string(have[1]) + ", the baseline " +
      std::to_string(width) + "x" + std::to_string(height);
    return result;
  };
  // A baseline larger than the render cannot match: its header is enough to say so.
  const DecodedImage decoded = decodePng(baseline, std::int64_t(have[0]) * have[1]);
  if (decoded.tooLarge)
  {
    return sizesDiffer(decoded.width, decoded.height);
  }
  if (!decoded.image)
  {
    result.unreadable = true;
    result.problem = baseline + ": " + decoded.problem;
    return result;
  }
  vtkImageData* image = decoded.image;
  int want[3];
  image->GetDimensions(want);
  if (have[0] != want[0] || have[1] != want[1])
  {
    return sizesDiffer(want[0], want[1]);
  }
  vtkNew<vtkImageExtractComponents> rgb; // a grey or RGBA baseline is compared as RGB
  rgb->SetInputData(image);
  if (image->GetNumberOfScalarComponents() >= 3)
  {
    rgb->SetComponents(0, 1, 2);
  }
  else
  {
    rgb->SetComponents(0, 0, 0);
  }
  vtkNew<vtkImageDifference> difference;
  difference->SetThreshold(16);
  difference->SetInputData(render);
  difference->SetImageConnection(rgb->GetOutputPort());
  difference->Update();
  result.error = difference->GetThresholdedError() / (double(have[0]) * have[1]);
  result.matches = result.error <= threshold;
  result.difference = difference->GetOutput();
  return result;
}
}
