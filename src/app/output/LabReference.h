// Comparing a render with a baseline PNG, for image regression tests.
#ifndef LabReference_h
#define LabReference_h

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace lablight
{
struct ReferenceComparison
{
  bool baselineMissing = false;
  double error = 1; // see compareWithReference
  bool matches = false;
  bool unreadable = false;                  // the baseline is no PNG that can be read
  std::string problem;                      // why the images could not be compared, or empty
  vtkSmartPointer<vtkImageData> difference; // VTK's difference image, when compared
};

/// The error is vtkImageDifference's thresholded error (per-channel differences below
/// 16/255 ignored, a 3x3 average and a shift of up to 2 pixels allowed, so anti-aliased
/// edges do not count) divided by the number of pixels: 0 for identical images, 1 at
/// most. The render matches when its error is at most `threshold`.
ReferenceComparison compareWithReference(vtkImageData* render, const std::string& baseline, double threshold);
}

#endif
