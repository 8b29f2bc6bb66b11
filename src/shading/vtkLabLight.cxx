#include "vtkLabLight.h"

#include <algorithm>

#include "LabLightParameters.h"

#include <vtkInformation.h>
#include <vtkInformationDoubleKey.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkLabLight);

vtkLabLight::vtkLabLight()
  : AmbientStrength(lablight::defaultAmbientStrength)
  , SpecularStrength(lablight::defaultSpecularStrength)
{
}

void vtkLabLight::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AmbientStrength: " << this->AmbientStrength << "\n";
  os << indent << "SpecularStrength: " << this->SpecularStrength << "\n";
  os << indent << "InnerConeAngle: " << this->InnerConeAngle << "\n";
  os << indent << "Shadows: " << (this->Shadows ? "On" : "Off") << "\n";
}

namespace
{
// The strength a plain vtkLight keeps under `key` in its information, else `otherwise`.
double keptStrength(vtkLight* light, vtkInformationDoubleKey* key, double otherwise)
{
  vtkInformation* info = light->GetInformation();
  return info && info->Has(key) ? info->Get(key) : otherwise;
}
}

vtkInformationKeyMacro(vtkLabLight, AMBIENT_STRENGTH, Double);
vtkInformationKeyMacro(vtkLabLight, SPECULAR_STRENGTH, Double);

double vtkLabLight::AmbientStrengthOf(vtkLight* light)
{
  auto* lab = vtkLabLight::SafeDownCast(light);
  return lab ? lab->GetAmbientStrength()
             : keptStrength(light, vtkLabLight::AMBIENT_STRENGTH(), lablight::defaultAmbientStrength);
}

double vtkLabLight::SpecularStrengthOf(vtkLight* light)
{
  auto* lab = vtkLabLight::SafeDownCast(light);
  return lab ? lab->GetSpecularStrength()
             : keptStrength(light, vtkLabLight::SPECULAR_STRENGTH(), lablight::defaultSpecularStrength);
}

bool vtkLabLight::HasOwnAmbientStrength(vtkLight* light)
{
  vtkInformation* info = light->GetInformation();
  return vtkLabLight::SafeDownCast(light) || (info && info->Has(vtkLabLight::AMBIENT_STRENGTH()));
}

double vtkLabLight::InnerConeAngleOf(vtkLight* light)
{
  auto* lab = vtkLabLight::SafeDownCast(light);
  const double cone = light->GetConeAngle();
  return lab && lab->GetInnerConeAngle() >= 0 ? std::min(lab->GetInnerConeAngle(), cone) : cone;
}

vtkLight* vtkLabLight::ShallowClone()
{
  vtkLabLight* clone = vtkLabLight::New();
  clone->DeepCopy(this);
  clone->AmbientStrength = this->AmbientStrength;
  clone->SpecularStrength = this->SpecularStrength;
  clone->InnerConeAngle = this->InnerConeAngle;
  clone->Shadows = this->Shadows;
  return clone;
}
