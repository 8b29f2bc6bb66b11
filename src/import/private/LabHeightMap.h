// A greyscale bump map (a height map) as the normal map it stands for, so that VTK's
// normal-map code draws it (lab8-lighting.md, Normal maps).
#ifndef LabHeightMap_h
#define LabHeightMap_h

#include <vtkSmartPointer.h>

class vtkImageData;

namespace lablight::obj
{
/// The tangent-space normal map of the heights (the first channel, 0 to 1): at each texel
/// n = normalize(-bm dh/du, -bm dh/dv, 1), the slopes per texel by central differences
/// (one-sided at the edges), encoded as RGB (n + 1) / 2.
vtkSmartPointer<vtkImageData> normalMapOfHeights(vtkImageData* heights, double bumpMultiplier);
}

#endif
