#include "vtkLabPolyDataMapper.h"

#include "LabLightRig.h"

#include <vtkActor.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLVertexBufferObjectGroup.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkShaderProgram.h>

#include <string>
#include <vector>

vtkStandardNewMacro(vtkLabPolyDataMapper);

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
}

void vtkLabPolyDataMapper::SetShadingModel(lablight::ShadingModel model)
{
  if (model != this->ShadingModel)
  {
    this->ShadingModel = model;
    this->Modified(); // rebuilds the shaders
  }
}

void vtkLabPolyDataMapper::SetUseMaps(bool use)
{
  if (use != this->UseMaps)
  {
    this->UseMaps = use;
    this->Modified(); // rebuilds the shaders
  }
}

bool vtkLabPolyDataMapper::LabShades(vtkOpenGLHelper& cellBO, vtkActor* actor)
{
  return actor->GetProperty()->GetLighting() && !this->DrawingVertices &&
    (isSurface(cellBO) || this->RendererLightComplexity[&cellBO] > 0);
}

bool vtkLabPolyDataMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  auto& info = this->PrimitiveInfo[&cellBO];
  auto asked = this->RendererLightComplexity.find(&cellBO);
  if (asked != this->RendererLightComplexity.end())
  {
    info.LastLightComplexity = asked->second; // so that VTK compares like with like
  }
  bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, actor);
  this->RendererLightComplexity[&cellBO] = info.LastLightComplexity;
  if (!this->LabShades(cellBO, actor))
  {
    return rebuild;
  }
  if (info.LastLightComplexity < 1)
  {
    info.LastLightComplexity = 1;
  }
  this->Rig = lablight::eyeSpaceLights(ren);
  const std::pair<size_t, size_t> counts(this->Rig.directional.size(), this->Rig.point.size());
  auto& built = this->BuiltLightCounts[&cellBO];
  rebuild = rebuild || built != counts;
  built = counts;
  return rebuild;
}

lablight::LabMaps vtkLabPolyDataMapper::MapsOf(vtkActor* actor)
{
  lablight::LabMaps maps;
  if (!this->UseMaps)
  {
    return maps;
  }
  std::vector<std::string> samplers;
  for (const auto& texture : this->GetTextures(actor))
  {
    samplers.push_back(texture.second);
  }
  maps = lablight::labMapsOf(samplers);
  const bool haveMaps = !maps.diffuse.empty() || !maps.specular.empty();
  if (haveMaps && this->VBOs->GetNumberOfComponents("tcoord") != 2)
  {
    if (!this->WarnedMapsWithoutTCoords)
    {
      vtkWarningMacro(<< "lab shading: the geometry has no 2D texture coordinates; its "
                         "diffuse and specular maps are ignored");
      this->WarnedMapsWithoutTCoords = true;
    }
    return {};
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
        int(this->Rig.directional.size()), int(this->Rig.point.size())));
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl", lablight::lightingImplementation());
    vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Impl", "");
    shaders[vtkShader::Fragment]->SetSource(fs);
  }
  this->Superclass::ReplaceShaderValues(shaders, ren, actor);
}

void vtkLabPolyDataMapper::SetLightingShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  if (!this->LabShades(cellBO, actor))
  {
    this->Superclass::SetLightingShaderParameters(cellBO, ren, actor);
    return;
  }
  lablight::sendLightRig(cellBO.Program, this->Rig); // gathered when the shader was checked
}
