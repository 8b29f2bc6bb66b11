// Comparing a render with a baseline PNG, for image regression tests.
#ifndef LabReference_h
#define LabReference_h

#include "LabMetrics.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace lablight
{
struct ReferenceComparison
{
  bool baselineMissing = false;
  double error = 1; // the metric's score (LabMetrics.h)
  bool matches = false;
  bool unreadable = false;                  // the baseline is no PNG that can be read
  std::string problem;                      // why the images could not be compared, or empty
  vtkSmartPointer<vtkImageData> difference; // the heat map (LabDifferenceImage.h), when compared
};

/// Compares two images (8-bit, any number of channels: a grey or RGBA one is compared as
/// RGB); images of different sizes do not match, with the sizes in `problem`.
ReferenceComparison compareImages(vtkImageData* render, vtkImageData* baseline, const ReferenceSettings& settings);

/// Reads the baseline PNG and compares the render with it.
ReferenceComparison compareWithReference(
  vtkImageData* render, const std::string& baseline, const ReferenceSettings& settings);
}

#endif
