#include "vtkLabPolyDataMapper.h"

#include "LabLightRig.h"
#include "LabShaderCode.h"
#include "LabShadowBaking.h"
#include "vtkLabLightGrid.h"
#include "vtkLabShading.h"
#include "vtkLabShadowMaps.h"

#include <vtkActor.h>
#include <vtkDataObject.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLVertexBufferObjectGroup.h>
#include <vtkProperty.h>
#include <vtkTexture.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>

#include <map>
#include <string>

vtkStandardNewMacro(vtkLabPolyDataMapper);

class vtkLabPolyDataMapper::vtkInternals
{
public:
  // This frame's lights, gathered when the primitive's shader was checked.
  lablight::LightRig Rig;
  struct Primitive
  {
    lablight::LightRig BuiltFor; // the lights its shader was written for
    lablight::LabMaps BuiltMaps; // and the maps (a map's texels can change whether it cuts out)
    bool Lit = false;            // whether the lab's code replaced VTK's lit colour
  };
  std::map<const vtkOpenGLHelper*, Primitive> Primitives;
  bool WarnedMapsWithoutTCoords = false;
};

vtkLabPolyDataMapper::vtkLabPolyDataMapper()
  : Internals(new vtkInternals)
{
  this->MapDataArrayToVertexAttribute(lablight::bitangentSignAttribute, lablight::bitangentSignArray,
    vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
}

vtkLabPolyDataMapper::~vtkLabPolyDataMapper() = default;

void vtkLabPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShadingModel: " << lablight::shadingModelName(this->ShadingModel) << "\n";
  os << indent << "ColorSpace: " << lablight::colorSpaceName(this->ColorSpace) << "\n";
  os << indent << "UseMaps: " << (this->UseMaps ? "On" : "Off") << "\n";
}

void vtkLabPolyDataMapper::SetShadingModel(lablight::ShadingModel model)
{
  if (model != this->ShadingModel)
  {
    this->ShadingModel = model;
    this->SettingsTime.Modified();
  }
}

void vtkLabPolyDataMapper::SetColorSpace(lablight::ColorSpace space)
{
  if (space != this->ColorSpace)
  {
    this->ColorSpace = space;
    this->SettingsTime.Modified();
  }
}

void vtkLabPolyDataMapper::SetUseMaps(bool use)
{
  if (use != this->UseMaps)
  {
    this->UseMaps = use;
    this->SettingsTime.Modified();
  }
}

void vtkLabPolyDataMapper::RenderPiece(vtkRenderer* ren, vtkActor* actor)
{
  // The maps are drawn by every prop, this one too, which leaves its textures unbound: they
  // are bound again for the draw that follows.
  if (!ren->GetSelector() && vtkLabShadowMaps::Of(ren)->Update(ren))
  {
    actor->GetProperty()->Render(actor, ren);
    if (actor->GetBackfaceProperty())
    {
      actor->GetBackfaceProperty()->BackfaceRender(actor, ren);
    }
    if (actor->GetTexture())
    {
      actor->GetTexture()->Render(ren);
    }
  }
  this->Superclass::RenderPiece(ren, actor);
}

bool vtkLabPolyDataMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, actor);
  this->Internals->Rig = lablight::eyeSpaceLights(ren);
  auto& primitive = this->Internals->Primitives[&cellBO];
  const lablight::LabMaps maps = this->MapsOf(actor);
  rebuild = rebuild || cellBO.ShaderSourceTime < this->SettingsTime ||
    !primitive.BuiltFor.sameShaderAs(this->Internals->Rig) || primitive.BuiltMaps != maps;
  primitive.BuiltFor = this->Internals->Rig;
  primitive.BuiltMaps = maps;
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
  const lablight::LightRig& rig = this->Internals->Rig;
  const lablight::LabMaps maps = this->MapsOf(actor);
  const lablight::Replacement declarations =
    lablight::declarationsReplacement(
      { this->ShadingModel, this->ColorSpace, maps, vtkLabShading::GetLinearFactors(actor->GetProperty()), true }, rig);
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  vtkShaderProgram::Substitute(fs, declarations.vtkText, declarations.code);
  shaders[vtkShader::Fragment]->SetSource(fs);

  this->Superclass::ReplaceShaderValues(shaders, ren, actor);

  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  const std::vector<lablight::Replacement> vertexReplacements = lablight::bitangentSignReplacements();
  lablight::replaceInShader(vs, vertexReplacements);
  lablight::checkReplacements(vs, vertexReplacements);
  shaders[vtkShader::Vertex]->SetSource(vs);

  fs = shaders[vtkShader::Fragment]->GetSource();
  std::vector<lablight::Replacement> replacements = lablight::labReplacements(rig);
  if (rig.empty() && actor->GetProperty()->GetLighting())
  {
    replacements.push_back(lablight::noLightReplacement(maps));
  }
  this->Internals->Primitives[this->LastBoundBO].Lit = lablight::replaceInShader(fs, replacements);
  replacements.push_back(declarations);
  lablight::checkReplacements(fs, replacements);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

void vtkLabPolyDataMapper::SetLightingShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  if (!this->Internals->Primitives[&cellBO].Lit)
  {
    this->Superclass::SetLightingShaderParameters(cellBO, ren, actor);
    return;
  }
  const lablight::LightRig& rig = this->Internals->Rig;
  // A shadow map needs no lighting: the grid stays the scene camera's, not rebuilt twice a frame.
  const bool baking = lablight::bakingShadowMap(actor);
  const lablight::GridUniforms grid = vtkLabLightGrid::Of(ren)->Prepare(ren, rig, this->ColorSpace, baking);
  lablight::setLabUniforms(cellBO.Program, lablight::labUniformValues(actor, rig, grid));
  // A map being drawn is not read.
  if (rig.shadowMaps > 0 && !baking)
  {
    lablight::setShadowUniforms(
      cellBO.Program, vtkLabShadowMaps::Of(ren)->Prepare(ren));
  }
}
