// The picture written beside a render that does not match its baseline.
#ifndef LabDifferenceImage_h
#define LabDifferenceImage_h

#include <vtkSmartPointer.h>

class vtkImageData;

namespace lablight
{
/// A heat map of the per-pixel difference (the largest of the channels' differences) over
/// the baseline greyed: where the images agree, the baseline's luminance at half contrast
/// (64 + L / 2); where they differ, red for the smallest change to yellow for 255, laid
/// over it at 40% to 100% opacity as the difference grows. Both images 8-bit RGB, one size.
vtkSmartPointer<vtkImageData> differenceHeatMap(vtkImageData* render, vtkImageData* baseline);
}

#endif
