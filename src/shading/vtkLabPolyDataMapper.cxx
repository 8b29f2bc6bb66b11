#include "vtkLabPolyDataMapper.h"

#include "LabLightRig.h"
#include "LabShaderCode.h"

#include <vtkActor.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLVertexBufferObjectGroup.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkShaderProgram.h>

#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkLabPolyDataMapper);

class vtkLabPolyDataMapper::vtkInternals
{
public:
  // The lighting complexity the renderer asked for, per primitive, before the lab raised
  // it to 1 so that VTK declares the normal and the eye-space position the lab needs.
  std::map<const vtkOpenGLHelper*, int> RendererLightComplexity;
  // This frame's lights, and the light counts each primitive's shader was built for.
  lablight::LightRig Rig;
  std::map<const vtkOpenGLHelper*, std::pair<size_t, size_t>> BuiltLightCounts;
  bool WarnedMapsWithoutTCoords = false;
};

vtkLabPolyDataMapper::vtkLabPolyDataMapper()
  : Internals(new vtkInternals)
{
}

vtkLabPolyDataMapper::~vtkLabPolyDataMapper() = default;

namespace
{
bool isSurface(const vtkOpenGLHelper& cellBO)
{
  return cellBO.PrimitiveType == vtkOpenGLPolyDataMapper::PrimitiveTris ||
    cellBO.PrimitiveType == vtkOpenGLPolyDataMapper::PrimitiveTriStrips;
}
}

void vtkLabPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShadingModel: " << lablight::shadingModelName(this->ShadingModel) << "\n";
  os << indent << "UseMaps: " << (this->UseMaps ? "On" : "Off") << "\n";
}

void vtkLabPolyDataMapper::SetShadingModel(lablight::ShadingModel model)
{
  if (model != this->ShadingModel)
  {
    this->ShadingModel = model;
    this->Modified(); // rebuilds the shaders
  }
}

bool vtkLabPolyDataMapper::LabShades(vtkOpenGLHelper& cellBO, vtkActor* actor)
{
  return actor->GetProperty()->GetLighting() && !this->DrawingVertices &&
    (isSurface(cellBO) || this->Internals->RendererLightComplexity[&cellBO] > 0);
}

bool vtkLabPolyDataMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  auto& info = this->PrimitiveInfo[&cellBO];
  auto asked = this->Internals->RendererLightComplexity.find(&cellBO);
  if (asked != this->Internals->RendererLightComplexity.end())
  {
    info.LastLightComplexity = asked->second; // so that VTK compares like with like
  }
  bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, actor);
  this->Internals->RendererLightComplexity[&cellBO] = info.LastLightComplexity;
  if (!this->LabShades(cellBO, actor))
  {
    return rebuild;
  }
  if (info.LastLightComplexity < 1)
  {
    info.LastLightComplexity = 1;
  }
  this->Internals->Rig = lablight::eyeSpaceLights(ren);
  const std::pair<size_t, size_t> counts(this->Internals->Rig.directional.size(), this->Internals->Rig.point.size());
  auto& built = this->Internals->BuiltLightCounts[&cellBO];
  rebuild = rebuild || built != counts;
  built = counts;
  return rebuild;
}

lablight::LabMaps vtkLabPolyDataMapper::MapsOf(vtkActor* actor)
{
  if (!this->UseMaps)
  {
    return {};
  }
  bool ignored = false;
  const lablight::LabMaps maps = lablight::labMapsOf(actor, this->VBOs->GetNumberOfComponents("tcoord"), &ignored);
  if (ignored && !this->Internals->WarnedMapsWithoutTCoords)
  {
    vtkWarningMacro(<< "lab shading: the geometry has no 2D texture coordinates; its "
                       "diffuse and specular maps are ignored");
    this->Internals->WarnedMapsWithoutTCoords = true;
  }
  return maps;
}

void vtkLabPolyDataMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor)
{
  if (this->LabShades(*this->LastBoundBO, actor))
  {
    // Substituted before VTK's own replacements, which then find these tags gone.
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec",
      lablight::lightingDeclarations(this->ShadingModel, this->MapsOf(actor),
        int(this->Internals->Rig.directional.size()), int(this->Internals->Rig.point.size())));
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl", lablight::lightingImplementation());
    vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Impl", "");
    shaders[vtkShader::Fragment]->SetSource(fs);
  }
  this->Superclass::ReplaceShaderValues(shaders, ren, actor);
}

void vtkLabPolyDataMapper::SetLightingShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  if (!this->LabShades(cellBO, actor))
  {
    this->Superclass::SetLightingShaderParameters(cellBO, ren, actor);
    return;
  }
  lablight::sendLightRig(cellBO.Program, this->Internals->Rig); // gathered when the shader was checked
}
