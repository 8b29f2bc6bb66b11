// vtkLabPolyDataMapper: VTK's polydata mapper with the lab's lighting in place of VTK's.
//
// The lab's GLSL (shaders/) replaces //VTK::Light::Dec and //VTK::Light::Impl, and
// //VTK::TCoord::Impl (VTK's multiply of the lit colour by every texture): texturing is
// the lab's diffuse map (sampler "diffuseTexture", else the actor's texture) and specular
// map ("specularTexture"). The material comes from the actor's vtkProperty:
//   Kd = Diffuse x DiffuseColor (or the point scalars' colours), Ks = Specular x SpecularColor,
//   Ns = SpecularPower (clamped to 1..1000), d = Opacity; Ambient and AmbientColor are unused.
// Lights are the renderer's (vtkLabLight.h says how their fields are read), sent every frame.
// Geometry without normals is shaded with its faces' normals; a property with lighting off,
// and lines or points with no normals, are drawn as VTK draws them.
#ifndef vtkLabPolyDataMapper_h
#define vtkLabPolyDataMapper_h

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

  void SetShadingModel(lablight::ShadingModel model);
  lablight::ShadingModel GetShadingModel() const { return this->ShadingModel; }

  /// Whether the diffuse and specular maps apply (on by default); off, every texel is 1. A
  /// change rebuilds the shaders.
  vtkSetMacro(UseMaps, bool);
  vtkGetMacro(UseMaps, bool);
  vtkBooleanMacro(UseMaps, bool);

protected:
  vtkLabPolyDataMapper();
  ~vtkLabPolyDataMapper() override;

  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override;
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor) override;
  void SetLightingShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override;

private:
  vtkLabPolyDataMapper(const vtkLabPolyDataMapper&) = delete;
  void operator=(const vtkLabPolyDataMapper&) = delete;

  /// Whether the shader of the primitive being drawn gets the lab's lighting.
  bool LabShades(vtkOpenGLHelper& cellBO, vtkActor* actor);
  lablight::LabMaps MapsOf(vtkActor* actor);

  lablight::ShadingModel ShadingModel = lablight::ShadingModel::BlinnPhong;
  bool UseMaps = true;
  class vtkInternals; // the light rig and per-primitive state, kept out of this header
  std::unique_ptr<vtkInternals> Internals;
};

#endif
