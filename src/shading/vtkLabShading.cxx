#include "vtkLabShading.h"

#include "LabShading.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkLabShading);

void vtkLabShading::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent); // only static functions: no settings of its own
}

namespace
{
lablight::ShadingModel modelOf(int model)
{
  return model == vtkLabShading::Phong ? lablight::ShadingModel::Phong : lablight::ShadingModel::BlinnPhong;
}
}

int vtkLabShading::Apply(vtkRenderer* renderer, int model)
{
  return lablight::applyLabShading(renderer, modelOf(model));
}

bool vtkLabShading::ApplyToActor(vtkActor* actor, int model)
{
  return lablight::applyLabShading(actor, modelOf(model));
}

bool vtkLabShading::Attach(vtkActor* actor, vtkRenderer* renderer, int model)
{
  return lablight::attachLabShading(actor, renderer, modelOf(model));
}
