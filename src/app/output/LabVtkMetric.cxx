// The vtk metric: what --reference has always used.
#include "LabMetrics.h"

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>

namespace lablight
{
double vtkDifferenceScore(vtkImageData* render, vtkImageData* baseline)
{
  vtkNew<vtkImageDifference> difference;
  difference->SetThreshold(16);
  difference->SetInputData(render);
  difference->SetImageData(baseline);
  difference->Update();
  int size[3];
  render->GetDimensions(size);
  return difference->GetThresholdedError() / (double(size[0]) * size[1]);
}
}
