// vtkLabShading: lablight::applyLabShading (LabShading.h) for the wrapped languages, with
// the shading model as a plain number.
#ifndef vtkLabShading_h
#define vtkLabShading_h

#include "LabLightShadingModule.h"

#include <vtkObject.h>

class vtkActor;
class vtkInformationDoubleKey;
class vtkInformationDoubleVectorKey;
class vtkInformationIntegerKey;
class vtkInformationObjectBaseKey;
class vtkProperty;
class vtkRenderer;

class LABLIGHTSHADING_EXPORT vtkLabShading : public vtkObject
{
public:
  static vtkLabShading* New();
  vtkTypeMacro(vtkLabShading, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Model
  {
    BlinnPhong = 0,
    Phong = 1
  };

  /// Gives every actor of the renderer the lab's lighting with `model` (BlinnPhong or
  /// Phong). Returns how many actors kept another kind of mapper, unshaded by the lab.
  static int Apply(vtkRenderer* renderer, int model = BlinnPhong);
  /// The same for one actor. Returns false when its mapper is of another kind and was kept.
  static bool ApplyToActor(vtkActor* actor, int model = BlinnPhong);

  /// The lab's lighting for one actor of the renderer with its mapper kept as it is,
  /// through the actor's shader property (lablight::attachLabShading).
  static bool Attach(vtkActor* actor, vtkRenderer* renderer, int model = BlinnPhong);

  /// The lab's shininess Ns (1 to 1000, as the contract clamps it) for a property:
  /// vtkProperty::SetSpecularPower stops at 128, so SetShininess keeps the value in the
  /// property's information (SHININESS) and sets SpecularPower to at most 128, which plain
  /// VTK shading uses. GetShininess is SpecularPower, or SHININESS while SpecularPower is
  /// at its ceiling of 128: a later SetSpecularPower below 128 is used as given.
  static void SetShininess(vtkProperty* property, double shininess);
  static double GetShininess(vtkProperty* property);
  static vtkInformationDoubleKey* SHININESS();

  /// The lab's emission Ke, added after the lights (times map_Ke's texel, the property
  /// texture "emissiveTexture"), kept in the property's information (EMISSION): VTK's
  /// EmissiveFactor is (1, 1, 1) by default and only scales its PBR emissive texture. With
  /// no EMISSION, Ke is the EmissiveFactor where the property has an emissive map, else 0.
  static void SetEmission(vtkProperty* property, const double emission[3]);
  static void GetEmission(vtkProperty* property, double emission[3]);
  static vtkInformationDoubleVectorKey* EMISSION();

  /// Whether the property's colours (Kd, Ks, Ke and the scalars' colours) are linear, as
  /// glTF's factors are: the sRGB colour space then decodes only its maps' texels. Kept in
  /// the property's information (LINEAR_FACTORS); set it before the first render.
  static void SetLinearFactors(vtkProperty* property, bool linear);
  static bool GetLinearFactors(vtkProperty* property);
  static vtkInformationIntegerKey* LINEAR_FACTORS();

  /// On an actor's property keys: the lab shading attached to it (attachLabShading).
  static vtkInformationObjectBaseKey* ATTACHED_SHADING();
  /// On a renderer's information: its point lights and screen tiles (vtkLabLightGrid).
  static vtkInformationObjectBaseKey* LIGHT_GRID();
  /// On a renderer's information: its shadow maps (vtkLabShadowMaps).
  static vtkInformationObjectBaseKey* SHADOW_MAPS();

  /// Shadows for every vtkLabLight of the renderer, or none (lablight::setShadows); one
  /// light's own: vtkLabLight::SetShadows.
  static void SetShadows(vtkRenderer* renderer, bool on);
  /// The renderer's shadow maps: a directional or spot map's side in texels (a point
  /// light's faces half that; default 2048) and the filter's side (1, 3, 5 or 7; default 3).
  static void SetShadowSettings(vtkRenderer* renderer, int resolution, int kernel);

protected:
  vtkLabShading() = default;
  ~vtkLabShading() override = default;

private:
  vtkLabShading(const vtkLabShading&) = delete;
  void operator=(const vtkLabShading&) = delete;
};

#endif
