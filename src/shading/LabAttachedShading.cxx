// The lab's lighting on an actor whose mapper stays as it is: the same GLSL as
// vtkLabPolyDataMapper's, given through the actor's vtkShaderProperty, and the renderer's
// lights sent on each draw by an observer of the mapper's UpdateShaderEvent.
#include "LabShading.h"

#include "LabLightRig.h"
#include "LabShaderCode.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLShaderProperty.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTexture.h>
#include <vtkWeakPointer.h>

namespace
{
class AttachedShading : public vtkCommand
{
public:
  static AttachedShading* New() { return new AttachedShading; }
  vtkTypeMacro(AttachedShading, vtkCommand);

  vtkWeakPointer<vtkActor> Actor;
  vtkWeakPointer<vtkRenderer> Renderer;
  lablight::ShadingModel Model = lablight::ShadingModel::BlinnPhong;

  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (!this->Actor || !this->Renderer)
    {
      return;
    }
    if (event == vtkCommand::StartEvent)
    {
      this->Replace(); // before the props draw: the light counts are compiled in
    }
    else if (event == vtkCommand::UpdateShaderEvent && this->Lit)
    {
      // Headlights have followed the camera by now, so the rig is gathered again.
      lablight::sendLightRig(static_cast<vtkShaderProgram*>(data), lablight::eyeSpaceLights(this->Renderer));
    }
  }

private:
  lablight::LabMaps Maps() const
  {
    auto* input = vtkPolyData::SafeDownCast(this->Actor->GetMapper()->GetInputDataObject(0, 0));
    vtkDataArray* tcoords = input ? input->GetPointData()->GetTCoords() : nullptr;
    return lablight::labMapsOf(this->Actor, tcoords ? tcoords->GetNumberOfComponents() : 0);
  }

  void Replace()
  {
    auto* shaders = vtkOpenGLShaderProperty::SafeDownCast(this->Actor->GetShaderProperty());
    if (!this->Actor->GetProperty()->GetLighting())
    {
      // Unlit, VTK declares no normal or eye-space position: its own unlit colour stays.
      if (this->Replaced)
      {
        shaders->ClearAllFragmentShaderReplacements();
      }
      this->Replaced = this->Lit = false;
      return;
    }
    this->Actor->GetMapper()->Update(); // so that the input's texture coordinates are known
    const lablight::LightRig rig = lablight::eyeSpaceLights(this->Renderer);
    const bool lit = !rig.directional.empty() || !rig.point.empty();
    // No light on: VTK declares no normal or eye-space position, and the lab's colour is black.
    const std::string declarations = lit
      ? lablight::lightingDeclarations(this->Model, this->Maps(), int(rig.directional.size()), int(rig.point.size()))
      : std::string();
    const std::string implementation =
      lit ? lablight::lightingImplementation() : "  gl_FragData[0] = vec4(0.0, 0.0, 0.0, opacity);\n";
    this->Lit = lit;
    if (this->Replaced && declarations == this->Declarations)
    {
      return;
    }
    this->Replaced = true;
    this->Declarations = declarations;
    shaders->ClearAllFragmentShaderReplacements();
    // Before VTK's own replacements, which then find these tags gone.
    shaders->AddFragmentShaderReplacement("//VTK::Light::Dec", true, declarations, false);
    shaders->AddFragmentShaderReplacement("//VTK::Light::Impl", true, implementation, false);
    shaders->AddFragmentShaderReplacement("//VTK::TCoord::Impl", true, "", false);
  }

  bool Replaced = false;
  bool Lit = false;
  std::string Declarations; // the code in place now: empty when no light is on
};
}

namespace lablight
{
bool attachLabShading(vtkActor* actor, vtkRenderer* renderer, ShadingModel model)
{
  auto* mapper = vtkOpenGLPolyDataMapper::SafeDownCast(actor->GetMapper());
  if (!mapper || !vtkOpenGLShaderProperty::SafeDownCast(actor->GetShaderProperty()))
  {
    return false;
  }
  vtkNew<AttachedShading> shading;
  shading->Actor = actor;
  shading->Renderer = renderer;
  shading->Model = model;
  renderer->AddObserver(vtkCommand::StartEvent, shading);
  mapper->AddObserver(vtkCommand::UpdateShaderEvent, shading);
  return true;
}
}
