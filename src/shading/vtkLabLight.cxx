#include "vtkLabLight.h"

#include <algorithm>

#include "LabLightParameters.h"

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

double vtkLabLight::AmbientStrengthOf(vtkLight* light)
{
  auto* lab = vtkLabLight::SafeDownCast(light);
  return lab ? lab->GetAmbientStrength() : lablight::defaultAmbientStrength;
}

double vtkLabLight::SpecularStrengthOf(vtkLight* light)
{
  auto* lab = vtkLabLight::SafeDownCast(light);
  return lab ? lab->GetSpecularStrength() : lablight::defaultSpecularStrength;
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
