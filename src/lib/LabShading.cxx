#include "LabShading.h"

#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cstring>

namespace lablight
{
int applyLabShading(vtkRenderer* renderer, ShadingModel model)
{
  int others = 0;
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    if (auto* lab = vtkLabPolyDataMapper::SafeDownCast(actor->GetMapper()))
    {
      lab->SetShadingModel(model);
      continue;
    }
    // Subclasses (composite, glyph mappers) draw differently and are left as they are.
    auto* plain = vtkOpenGLPolyDataMapper::SafeDownCast(actor->GetMapper());
    if (!plain || std::strcmp(plain->GetClassName(), "vtkOpenGLPolyDataMapper") != 0)
    {
      ++others;
      continue;
    }
    vtkNew<vtkLabPolyDataMapper> lab;
    // vtkOpenGLPolyDataMapper's own copy adds only its deprecated shader-code fields.
    lab->vtkPolyDataMapper::ShallowCopy(plain);
    lab->SetShadingModel(model);
    actor->SetMapper(lab);
  }
  return others;
}
}
