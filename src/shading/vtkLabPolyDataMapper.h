// vtkLabPolyDataMapper: VTK's polydata mapper with the lab's lighting in place of VTK's.
//
// VTK writes its whole shader, with every hook of its render passes and features; the lab's
// GLSL (shaders/) then takes the place of VTK's final lit colour and of its multiply of that
// colour by every texture (LabShaderCode.h). Texturing is the lab's diffuse map (sampler
// "diffuseTexture", else the actor's texture) and specular map ("specularTexture"), each
// with its own texture transform. The material comes from the actor's vtkProperty:
//   Kd = Diffuse x DiffuseColor (or the scalars' colours), Ks = Specular x SpecularColor,
//   Ns = vtkLabShading::GetShininess (SpecularPower, or above 128 what SetShininess gave),
//   d = Opacity; Ambient and AmbientColor are unused.
// A normal map ("normalTex", with the mesh's tangents) is VTK's, its bitangent turned by the
// point array "BitangentSign" where the mesh has one (-1: mirrored texture coordinates).
// Lights are the renderer's (vtkLabLight.h says how their fields are read), sent every frame.
// What VTK draws unlit (lighting off, lines and points without normals) stays VTK's, and so
// do its selections and vertices; edges keep their colour; the lab's shadows
// (vtkLabLight::Shadows), VTK's shadow-map pass's and SSAO apply to the lab's colour.
#ifndef vtkLabPolyDataMapper_h
#define vtkLabPolyDataMapper_h

#include "LabColorSpace.h"
#include "LabLightShadingModule.h"
#include "LabShadingModel.h"

#include <vtkOpenGLPolyDataMapper.h>

#include <memory>

namespace lablight
{
struct LabMaps;
}

class LABLIGHTSHADING_EXPORT vtkLabPolyDataMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkLabPolyDataMapper* New();
  vtkTypeMacro(vtkLabPolyDataMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A change rebuilds the shaders, not the vertex buffers.
  void SetShadingModel(lablight::ShadingModel model);
  lablight::ShadingModel GetShadingModel() const { return this->ShadingModel; }

  /// Linear (the default, the lab's) or sRGB (LabColorSpace.h); a change rebuilds the shaders.
  void SetColorSpace(lablight::ColorSpace space);
  lablight::ColorSpace GetColorSpace() const { return this->ColorSpace; }

  /// Whether the diffuse and specular maps apply (on by default); off, every texel is 1. A
  /// change rebuilds the shaders, not the vertex buffers.
  void SetUseMaps(bool use);
  vtkGetMacro(UseMaps, bool);
  vtkBooleanMacro(UseMaps, bool);

protected:
  vtkLabPolyDataMapper();
  ~vtkLabPolyDataMapper() override;

  /// The renderer's shadow maps are brought up to date before the first lab actor draws.
  void RenderPiece(vtkRenderer* ren, vtkActor* actor) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override;
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor) override;
  void SetLightingShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override;

private:
  vtkLabPolyDataMapper(const vtkLabPolyDataMapper&) = delete;
  void operator=(const vtkLabPolyDataMapper&) = delete;

  lablight::LabMaps MapsOf(vtkActor* actor);

  lablight::ShadingModel ShadingModel = lablight::ShadingModel::BlinnPhong;
  lablight::ColorSpace ColorSpace = lablight::ColorSpace::Linear;
  bool UseMaps = true;
  vtkTimeStamp SettingsTime; // the last change of the model or the maps
  class vtkInternals;        // the light rig and per-primitive state, kept out of this header
  std::unique_ptr<vtkInternals> Internals;
};

#endif
