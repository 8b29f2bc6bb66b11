#include "LabReference.h"

#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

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
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(baseline.c_str()))
  {
    result.unreadable = true;
    result.problem = baseline + ": not a PNG that can be read";
    return result;
  }
  reader->SetFileName(baseline.c_str());
  reader->Update();
  int have[3];
  int want[3];
  render->GetDimensions(have);
  reader->GetOutput()->GetDimensions(want);
  if (have[0] != want[0] || have[1] != want[1])
  {
    result.problem = "the render is " + std::to_string(have[0]) + "x" + std::to_string(have[1]) + ", the baseline " +
      std::to_string(want[0]) + "x" + std::to_string(want[1]);
    return result;
  }
  vtkNew<vtkImageExtractComponents> rgb; // a grey or RGBA baseline is compared as RGB
  rgb->SetInputConnection(reader->GetOutputPort());
  if (reader->GetOutput()->GetNumberOfScalarComponents() >= 3)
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
