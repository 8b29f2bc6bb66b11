#include "vtkLabShading.h"

#include "LabShading.h"

#include <vtkInformation.h>
#include <vtkInformationDoubleKey.h>
#include <vtkInformationDoubleVectorKey.h>
#include <vtkInformationIntegerKey.h>
#include <vtkInformationObjectBaseKey.h>
#include <vtkObjectFactory.h>
#include <vtkProperty.h>

#include <algorithm>

vtkStandardNewMacro(vtkLabShading);
vtkInformationKeyMacro(vtkLabShading, SHININESS, Double);
vtkInformationKeyMacro(vtkLabShading, LINEAR_FACTORS, Integer);
vtkInformationKeyMacro(vtkLabShading, ATTACHED_SHADING, ObjectBase);
vtkInformationKeyMacro(vtkLabShading, LIGHT_GRID, ObjectBase);
vtkInformationKeyMacro(vtkLabShading, SHADOW_MAPS, ObjectBase);
vtkInformationKeyRestrictedMacro(vtkLabShading, EMISSION, DoubleVector, 3);

namespace
{
constexpr double vtkMaxSpecularPower = 128; // vtkProperty's clamp
}

void vtkLabShading::SetShininess(vtkProperty* property, double shininess)
{
  property->GetInformation()->Set(SHININESS(), shininess);
  property->SetSpecularPower(std::min(shininess, vtkMaxSpecularPower));
}

void vtkLabShading::SetEmission(vtkProperty* property, const double emission[3])
{
  property->GetInformation()->Set(EMISSION(), emission, 3);
}

void vtkLabShading::GetEmission(vtkProperty* property, double emission[3])
{
  vtkInformation* info = property->GetInformation();
  const double* factor = property->GetEmissiveFactor();
  const bool mapped = property->GetTexture("emissiveTexture") != nullptr;
  for (int i = 0; i < 3; ++i)
  {
    emission[i] = info && info->Has(EMISSION()) ? info->Get(EMISSION())[i] : mapped ? factor[i] : 0.0;
  }
}

void vtkLabShading::SetLinearFactors(vtkProperty* property, bool linear)
{
  property->GetInformation()->Set(LINEAR_FACTORS(), linear ? 1 : 0);
}

bool vtkLabShading::GetLinearFactors(vtkProperty* property)
{
  vtkInformation* info = property->GetInformation();
  return info && info->Has(LINEAR_FACTORS()) && info->Get(LINEAR_FACTORS()) != 0;
}

double vtkLabShading::GetShininess(vtkProperty* property)
{
  vtkInformation* info = property->GetInformation();
  const double power = property->GetSpecularPower();
  return power >= vtkMaxSpecularPower && info && info->Has(SHININESS()) ? info->Get(SHININESS()) : power;
}

void vtkLabShading::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent); // only static functions: no settings of its own
}

namespace
{
lablight::ShadingModel modelOf(int model)
{
  return model == vtkLabShading::Phong ? lablight::ShadingModel::Phong : lablight::ShadingModel::BlinnPhong;
}
}

int vtkLabShading::Apply(vtkRenderer* renderer, int model)
{
  return lablight::applyLabShading(renderer, modelOf(model));
}

bool vtkLabShading::ApplyToActor(vtkActor* actor, int model)
{
  return lablight::applyLabShading(actor, modelOf(model));
}

bool vtkLabShading::Attach(vtkActor* actor, vtkRenderer* renderer, int model)
{
  return lablight::attachLabShading(actor, renderer, modelOf(model));
}

void vtkLabShading::SetShadows(vtkRenderer* renderer, bool on)
{
  lablight::setShadows(renderer, on);
}

void vtkLabShading::SetShadowSettings(vtkRenderer* renderer, int resolution, int kernel)
{
  lablight::setShadowSettings(renderer, { resolution, kernel });
}
