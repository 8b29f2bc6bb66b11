#include "LabShading.h"

#include "vtkLabLight.h"
#include "vtkLabPolyDataMapper.h"
#include "vtkLabShadowMaps.h"

#include <vtkLightCollection.h>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkRenderer.h>

#include <cstring>
#include <map>

namespace lablight
{
namespace
{
// A plain polydata mapper, which the lab's mapper can stand in for; null for any other.
vtkOpenGLPolyDataMapper* plainMapper(vtkMapper* mapper)
{
  // Subclasses (composite data's) draw differently: the shading is attached to them instead.
  auto* plain = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  return plain && std::strcmp(plain->GetClassName(), "vtkOpenGLPolyDataMapper") == 0 ? plain : nullptr;
}

vtkSmartPointer<vtkLabPolyDataMapper> labReplacement(vtkOpenGLPolyDataMapper* plain, ShadingModel model)
{
  auto lab = vtkSmartPointer<vtkLabPolyDataMapper>::New();
  // vtkPolyDataMapper's copy, not vtkOpenGLPolyDataMapper's with its deprecated shader code;
  // neither copies the rest, which is VTK's since 9.0.
  lab->vtkPolyDataMapper::ShallowCopy(plain);
  lab->SetPointIdArrayName(plain->GetPointIdArrayName());
  lab->SetCellIdArrayName(plain->GetCellIdArrayName());
  lab->SetProcessIdArrayName(plain->GetProcessIdArrayName());
  lab->SetCompositeIdArrayName(plain->GetCompositeIdArrayName());
  lab->SetSelection(plain->GetSelection());
  lab->SetSeamlessU(plain->GetSeamlessU());
  lab->SetSeamlessV(plain->GetSeamlessV());
  lab->SetVBOShiftScaleMethod(plain->GetVBOShiftScaleMethod());
  lab->SetPauseShiftScale(plain->GetPauseShiftScale());
  lab->SetPopulateSelectionSettings(plain->GetPopulateSelectionSettings());
  lab->SetShadingModel(model);
  return lab;
}
}

int applyLabShading(vtkRenderer* renderer, ShadingModel model)
{
  int others = 0;
  // Actors that shared a mapper share its lab replacement, so their geometry is uploaded once.
  std::map<vtkMapper*, vtkSmartPointer<vtkLabPolyDataMapper>> replacements;
  forEachActor(renderer,
    [&](vtkActor* actor)
    {
      if (auto* lab = vtkLabPolyDataMapper::SafeDownCast(actor->GetMapper()))
      {
        lab->SetShadingModel(model);
        return;
      }
      auto* plain = plainMapper(actor->GetMapper());
      if (!plain)
      {
        // Composite, glyph and other polydata mappers keep their own and get the shading attached.
        others += attachLabShading(actor, renderer, model) ? 0 : 1;
        return;
      }
      auto& lab = replacements[plain];
      if (!lab)
      {
        lab = labReplacement(plain, model);
      }
      actor->SetMapper(lab);
    });
  return others;
}

bool applyLabShading(vtkActor* actor, ShadingModel model)
{
  if (auto* lab = vtkLabPolyDataMapper::SafeDownCast(actor->GetMapper()))
  {
    lab->SetShadingModel(model);
    return true;
  }
  auto* plain = plainMapper(actor->GetMapper());
  if (plain)
  {
    actor->SetMapper(labReplacement(plain, model));
  }
  return plain != nullptr;
}

void setShadowSettings(vtkRenderer* renderer, const ShadowSettings& settings)
{
  vtkLabShadowMaps::Of(renderer)->SetSettings(settings);
}

ShadowSettings shadowSettings(vtkRenderer* renderer)
{
  return vtkLabShadowMaps::Of(renderer)->GetSettings();
}

void setShadows(vtkRenderer* renderer, bool on)
{
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (auto* lab = vtkLabLight::SafeDownCast(light))
    {
      lab->SetShadows(on);
    }
  }
}

void forEachActor(vtkRenderer* renderer, const std::function<void(vtkActor*)>& visit)
{
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    visit(actor);
  }
}
}
