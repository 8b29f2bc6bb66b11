#include "LabShading.h"

#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cstring>
#include <map>

namespace lablight
{
int applyLabShading(vtkRenderer* renderer, ShadingModel model)
{
  int others = 0;
  // Actors that shared a mapper share its lab replacement, so their geometry is uploaded once.
  std::map<vtkMapper*, vtkSmartPointer<vtkLabPolyDataMapper>> replacements;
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
    auto& lab = replacements[plain];
    if (!lab)
    {
      lab = vtkSmartPointer<vtkLabPolyDataMapper>::New();
      // vtkPolyDataMapper's copy: vtkOpenGLPolyDataMapper's adds only deprecated shader code.
      lab->vtkPolyDataMapper::ShallowCopy(plain);
      lab->SetShadingModel(model);
    }
    actor->SetMapper(lab);
  }
  return others;
}
}
