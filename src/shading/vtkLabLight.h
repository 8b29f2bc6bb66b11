// vtkLabLight: a vtkLight with the lab's per-light ambient and specular strengths.
//
// How the lab's light maps onto vtkLight (any vtkLight works; this class adds two numbers):
//   colour C           = Intensity x DiffuseColor (vtkLight::SetColor sets it)
//   ambient strength a = AmbientStrength here  } by default, and for a plain vtkLight
//   specular strength s = SpecularStrength here } without AMBIENT_STRENGTH or
//                                                  SPECULAR_STRENGTH in its information
//                                                  (ParaView's lights carry them), the
//                                                  lab's (LabLightParameters.h)
//   directional        = not Positional; travels from Position towards FocalPoint
//   point light        = Positional with ConeAngle >= 90, attenuated by AttenuationValues
//                        (Kc, Kl, Kq) over the eye-space distance
//   spot light         = Positional with ConeAngle < 90: the outer cone; InnerConeAngle here
//                        the inner one (a plain vtkLight's is its ConeAngle: a hard edge);
//                        its axis from Position towards FocalPoint; VTK's Exponent is unused
//   switched off       = ignored
//   Shadows here       = casts shadows under the lab shading: shadow maps that the lab
//                        draws itself (vtkLabShadowMaps), any kind of light; VTK's own
//                        shadow passes read vtkLight's ShadowAttenuation instead
// AmbientColor and SpecularColor of vtkLight are not used.
#ifndef vtkLabLight_h
#define vtkLabLight_h

#include "LabLightShadingModule.h"
#include <vtkLight.h>

class vtkInformationDoubleKey;

class LABLIGHTSHADING_EXPORT vtkLabLight : public vtkLight
{
public:
  static vtkLabLight* New();
  vtkTypeMacro(vtkLabLight, vtkLight);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetClampMacro(AmbientStrength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AmbientStrength, double);
  vtkSetClampMacro(SpecularStrength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SpecularStrength, double);
  /// A spot light's inner cone in degrees; negative (the default): its ConeAngle.
  vtkSetMacro(InnerConeAngle, double);
  vtkGetMacro(InnerConeAngle, double);

  /// The strengths of any vtkLight: a vtkLabLight's own; else those in its information
  /// (AMBIENT_STRENGTH, SPECULAR_STRENGTH), where a vtkLight that is no vtkLabLight (as
  /// ParaView's are) keeps them; else the defaults.
  static double AmbientStrengthOf(vtkLight* light);
  static double SpecularStrengthOf(vtkLight* light);
  /// Whether the ambient strength is the light's own (a vtkLabLight's, or AMBIENT_STRENGTH),
  /// not the default that the light rig divides among the lights without one.
  static bool HasOwnAmbientStrength(vtkLight* light);
  static vtkInformationDoubleKey* AMBIENT_STRENGTH();
  static vtkInformationDoubleKey* SPECULAR_STRENGTH();
  /// A spot light's inner cone: a vtkLabLight's own, at most its ConeAngle; else ConeAngle.
  static double InnerConeAngleOf(vtkLight* light);

  /// Whether the light casts shadows in the lab shading (off by default): where something
  /// opaque stands between a fragment and the light, the light gives only its ambient term.
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);

  vtkLight* ShallowClone() override;

protected:
  vtkLabLight();
  ~vtkLabLight() override = default;

  double AmbientStrength;
  double SpecularStrength;
  double InnerConeAngle = -1;
  bool Shadows = false;

private:
  vtkLabLight(const vtkLabLight&) = delete;
  void operator=(const vtkLabLight&) = delete;
};

#endif
