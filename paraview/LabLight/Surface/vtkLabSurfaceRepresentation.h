// vtkLabSurfaceRepresentation: ParaView's Surface drawn with the lab's lighting ("Lab Surface").
//
// The surface's actor gets the lab shading attached (lablight::attachLabShading): its
// composite mapper and LOD mapper stay ParaView's, and the lab's GLSL goes in through the
// actor's shader property, lit by every light of the view (vtkLabLight.h says how a vtkLight
// is read; ParaView's lights carry the lab's strengths through vtkLabLightStrengthProperty).
// ParaView's material properties are the lab's terms: DiffuseColor (or the coloured array
// through its lookup table) x Diffuse is Kd, SpecularColor x Specular is Ks, SpecularPower
// is Ns up to 1000; Ambient and AmbientColor are unused, as in vtkLabPolyDataMapper. The
// representation's own shader replacements (UseShaderReplacements) give way to the lab's.
#ifndef vtkLabSurfaceRepresentation_h
#define vtkLabSurfaceRepresentation_h

#include "LabLightParaViewModule.h"

#include <vtkGeometryRepresentationWithFaces.h>

class LABLIGHTPARAVIEW_EXPORT vtkLabSurfaceRepresentation : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkLabSurfaceRepresentation* New();
  vtkTypeMacro(vtkLabSurfaceRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// 0: Blinn-Phong (the lab's default), 1: Phong (vtkLabShading::Model).
  void SetLabShadingModel(int model);
  vtkGetMacro(LabShadingModel, int);

  /// 0: linear (the default, the lab's own), 1: sRGB (lablight::ColorSpace).
  void SetLabColorSpace(int space);
  vtkGetMacro(LabColorSpace, int);

  /// Ns, 1 to 1000 as the contract clamps it (vtkLabShading::SetShininess: vtkProperty's
  /// SpecularPower alone stops at 128).
  void SetSpecularPower(double power) override;

  /// The lab's shading is attached to the actor in the view's renderer.
  bool AddToView(vtkView* view) override;

protected:
  vtkLabSurfaceRepresentation();
  ~vtkLabSurfaceRepresentation() override = default;

private:
  vtkLabSurfaceRepresentation(const vtkLabSurfaceRepresentation&) = delete;
  void operator=(const vtkLabSurfaceRepresentation&) = delete;

  /// A look setting from its property: 0 or 1 (`choices` says what each is), else refused.
  void SetLookSetting(int& setting, int value, const char* choices);
  void UpdateLabLook();

  int LabShadingModel = 0;
  int LabColorSpace = 0;
};

#endif
