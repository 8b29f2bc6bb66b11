// Applying the lab's lighting to a whole scene in one call.
#ifndef LabShading_h
#define LabShading_h

#include "LabShadingModel.h"

class vtkRenderer;

namespace lablight
{
/// Gives every actor of the renderer the lab's lighting with `model`: each plain polydata
/// mapper is replaced by a vtkLabPolyDataMapper with its input and settings, and lab mappers
/// switch model. Returns how many actors kept another kind of mapper, unshaded by the lab.
int applyLabShading(vtkRenderer* renderer, ShadingModel model = ShadingModel::BlinnPhong);
}

#endif
