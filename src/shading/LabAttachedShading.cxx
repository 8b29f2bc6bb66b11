// The lab's lighting on an actor whose mapper stays as it is: the same GLSL and the same
// replacements as vtkLabPolyDataMapper's (LabShaderCode.h), given through the actor's
// vtkShaderProperty, and the lights as its custom uniforms, set before each render (the
// point lights' textures bound then, until the render ends: vtkLabLightGrid). Any
// mapper that draws through vtkOpenGLPolyDataMapper's shaders takes it: composite data's
// helpers and vtkOpenGLGlyph3DMapper's instanced glyphs too.
#include "LabShading.h"

#include "LabLightRig.h"
#include "LabShaderCode.h"
#include "vtkLabLightGrid.h"
#include "vtkLabPolyDataMapper.h"
#include "vtkLabShading.h"
#include "vtkLabShadowMaps.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkGlyph3DMapper.h>
#include <vtkInformation.h>
#include <vtkInformationObjectBaseKey.h>
#include <vtkLightCollection.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLShaderProperty.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkUniforms.h>
#include <vtkWeakPointer.h>

#include <map>

namespace
{
class AttachedShading : public vtkCommand
{
public:
  static AttachedShading* New() { return new AttachedShading; }
  vtkTypeMacro(AttachedShading, vtkCommand);

  vtkWeakPointer<vtkActor> Actor;
  vtkWeakPointer<vtkRenderer> Renderer;
  lablight::LabLook Look;

  // Before the props draw: the light counts and the maps are compiled in. An actor that draws
  // nothing (hidden, or its mapper given no input yet, as ParaView's representations that are
  // not shown) is left until it does.
  void Execute(vtkObject*, unsigned long, void*) override
  {
    vtkMapper* mapper = this->Actor ? this->Actor->GetMapper() : nullptr;
    if (!mapper || !this->Renderer || !this->Actor->GetVisibility() || mapper->GetNumberOfInputConnections(0) == 0)
    {
      return;
    }
    vtkRenderer* renderer = this->Renderer;
    if (renderer->GetLights()->GetNumberOfItems() == 0 && renderer->GetAutomaticLightCreation())
    {
      renderer->CreateLight(); // what VTK would do later in this frame: count its headlight now
    }
    renderer->UpdateLightsGeometryToFollowCamera(); // headlights and camera lights, for this camera
    const lablight::LightRig rig = lablight::eyeSpaceLights(renderer);
    this->Replace(rig);
    auto* shaders = vtkOpenGLShaderProperty::SafeDownCast(this->Actor->GetShaderProperty());
    const lablight::GridUniforms grid =
      vtkLabLightGrid::Of(renderer)->Prepare(renderer, rig, lablight::ColorSpace::Linear);
    lablight::setLabUniforms(shaders->GetFragmentCustomUniforms(), lablight::labUniformValues(this->Actor, rig, grid));
    // Declared now: the shadow maps may be drawn with this shader before SetShadowUniforms.
    lablight::setShadowUniforms(shaders->GetFragmentCustomUniforms(), lablight::paddedShadowUniforms({}));
    this->HasShadows = rig.shadowMaps > 0;
  }

  // After every attached actor's shaders and uniforms, before the props draw: the shadow maps
  // (drawn with those shaders where they changed) and their uniforms.
  void SetShadowUniforms()
  {
    if (!this->Actor || !this->Renderer || !this->HasShadows)
    {
      return; // without shadows the blank ones Execute declared stay
    }
    auto* shaders = vtkOpenGLShaderProperty::SafeDownCast(this->Actor->GetShaderProperty());
    lablight::setShadowUniforms(
      shaders->GetFragmentCustomUniforms(), vtkLabShadowMaps::Of(this->Renderer)->Prepare(this->Renderer));
  }

private:
  // The texture coordinates are the input's, or its first polydata block's.
  lablight::LabMaps Maps() const
  {
    vtkDataObject* input = this->Actor->GetMapper()->GetInputDataObject(0, 0);
    auto* polydata = vtkPolyData::SafeDownCast(input);
    if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
    {
      vtkSmartPointer<vtkCompositeDataIterator> it =
        vtkSmartPointer<vtkCompositeDataIterator>::Take(composite->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal() && !polydata; it->GoToNextItem())
      {
        polydata = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
      }
    }
    vtkDataArray* tcoords = polydata ? polydata->GetPointData()->GetTCoords() : nullptr;
    return lablight::labMapsOf(this->Actor, tcoords ? tcoords->GetNumberOfComponents() : 0);
  }

  void Replace(const lablight::LightRig& rig)
  {
    this->Actor->GetMapper()->Update(); // so that the input's texture coordinates are known
    lablight::LabCodeSettings settings;
    settings.model = this->Look.model;
    settings.colorSpace = this->Look.colorSpace;
    settings.maps = this->Look.maps ? this->Maps() : lablight::LabMaps{};
    settings.linearFactors = vtkLabShading::GetLinearFactors(this->Actor->GetProperty());
    settings.declareUniforms = false;
    const lablight::Replacement declarations = lablight::declarationsReplacement(settings, rig);
    std::vector<lablight::Replacement> replacements = lablight::labReplacements(rig);
    for (const auto& r : lablight::gridSamplerDeclarations())
    {
      replacements.push_back(r);
    }
    if (rig.empty() && this->Actor->GetProperty()->GetLighting())
    {
      replacements.push_back(lablight::noLightReplacement(settings.maps));
    }
    if (declarations == this->Declarations && replacements == this->Replacements)
    {
      return; // unchanged: the shaders stay as they were built
    }
    this->Declarations = declarations;
    this->Replacements = replacements;
    this->Checked.clear();
    auto* shaders = vtkOpenGLShaderProperty::SafeDownCast(this->Actor->GetShaderProperty());
    shaders->ClearAllFragmentShaderReplacements();
    // Before VTK's own replacements, which keep the tag; the rest once VTK has written its shader.
    shaders->AddFragmentShaderReplacement(declarations.vtkText, true, declarations.code, false);
    for (const auto& r : replacements)
    {
      shaders->AddFragmentShaderReplacement(r.vtkText, false, r.code, false);
    }
  }

public:
  // VTK made the replacements: each program the mapper draws with is checked once, as VTK
  // compiled it (vtkCompositePolyDataMapper2 passes its helpers' programs on; vtkGlyph3DMapper's
  // do not).
  void Check(vtkShaderProgram* program)
  {
    auto& checked = this->Checked[program];
    if (checked.GetPointer() == program || !program->GetFragmentShader())
    {
      return;
    }
    checked = program;
    std::vector<lablight::Replacement> all = this->Replacements;
    all.push_back(this->Declarations);
    vtkShader* geometry = program->GetGeometryShader();
    lablight::checkReplacements(program->GetFragmentShader()->GetSource(),
      lablight::asCompiled(all, geometry && !geometry->GetSource().empty()));
    if (vtkShader* vertex = program->GetVertexShader())
    {
      lablight::checkReplacements(vertex->GetSource(), lablight::bitangentSignReplacements());
    }
  }

private:
  lablight::Replacement Declarations;
  std::vector<lablight::Replacement> Replacements;
  // A program's entry is null once it is deleted: a program made again at its address is checked.
  std::map<vtkShaderProgram*, vtkWeakPointer<vtkShaderProgram>> Checked;
  bool HasShadows = false;
};

// Whether the mapper draws through vtkOpenGLPolyDataMapper's shaders, which the lab's
// replacements are written for.
bool drawsPolyDataShaders(vtkMapper* mapper)
{
  return vtkOpenGLPolyDataMapper::SafeDownCast(mapper) || vtkGlyph3DMapper::SafeDownCast(mapper);
}
}

namespace lablight
{
bool attachLabShading(vtkActor* actor, vtkRenderer* renderer, ShadingModel model)
{
  if (!drawsPolyDataShaders(actor->GetMapper()) || !vtkOpenGLShaderProperty::SafeDownCast(actor->GetShaderProperty()))
  {
    return false;
  }
  vtkInformation* keys = actor->GetPropertyKeys();
  if (!keys)
  {
    vtkNew<vtkInformation> created;
    actor->SetPropertyKeys(created);
    keys = created;
  }
  // Attached before to this renderer: only the model changes.
  if (auto* attached = AttachedShading::SafeDownCast(keys->Get(vtkLabShading::ATTACHED_SHADING())))
  {
    if (attached->Renderer == renderer)
    {
      attached->Look.model = model;
      return true;
    }
  }
  // Each point's bitangent sign, where the mapper draws polydata itself (composite data's
  // helpers are given none: VTK's frame).
  if (auto* polydata = vtkOpenGLPolyDataMapper::SafeDownCast(actor->GetMapper()))
  {
    polydata->MapDataArrayToVertexAttribute(
      bitangentSignAttribute, bitangentSignArray, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  }
  auto* shaders = vtkOpenGLShaderProperty::SafeDownCast(actor->GetShaderProperty());
  for (const Replacement& r : bitangentSignReplacements())
  {
    shaders->AddVertexShaderReplacement(r.vtkText, false, r.code, false);
  }
  vtkNew<AttachedShading> shading;
  shading->Actor = actor;
  shading->Renderer = renderer;
  shading->Look.model = model;
  // Shaders first (priority -0.5), then the shadow maps and their uniforms (priority -1); both
  // after the renderer's own start observers (priority 0), which may set its camera: ParaView's
  // vtkSynchronizedRenderers gives each rank the first rank's camera there.
  renderer->AddObserver(vtkCommand::StartEvent, shading, -0.5);
  vtkNew<vtkCallbackCommand> shadows;
  shadows->SetClientData(shading.Get());
  shadows->SetCallback(
    [](vtkObject*, unsigned long, void* shading, void*) { static_cast<AttachedShading*>(shading)->SetShadowUniforms(); });
  renderer->AddObserver(vtkCommand::StartEvent, shadows, -1.0);
  vtkNew<vtkCallbackCommand> check;
  check->SetClientData(shading.Get());
  check->SetCallback([](vtkObject*, unsigned long, void* shading, void* program)
    { static_cast<AttachedShading*>(shading)->Check(static_cast<vtkShaderProgram*>(program)); });
  actor->GetMapper()->AddObserver(vtkCommand::UpdateShaderEvent, check);
  keys->Set(vtkLabShading::ATTACHED_SHADING(), shading);
  return true;
}

bool setLabLook(vtkActor* actor, const LabLook& look)
{
  if (auto* mapper = vtkLabPolyDataMapper::SafeDownCast(actor->GetMapper()))
  {
    mapper->SetShadingModel(look.model);
    mapper->SetUseMaps(look.maps);
    mapper->SetColorSpace(look.colorSpace);
    return true;
  }
  vtkInformation* keys = actor->GetPropertyKeys();
  auto* attached = keys ? AttachedShading::SafeDownCast(keys->Get(vtkLabShading::ATTACHED_SHADING())) : nullptr;
  if (attached)
  {
    attached->Look = look;
  }
  return attached != nullptr;
}

void setLabLook(vtkRenderer* renderer, const LabLook& look)
{
  forEachActor(renderer, [&look](vtkActor* actor) { setLabLook(actor, look); });
}
}
