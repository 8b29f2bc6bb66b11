#include "LabShadingKeys.h"

#include <vtkInformation.h>
#include <vtkInformationDoubleKey.h>
#include <vtkInformationDoubleVectorKey.h>
#include <vtkInformationIntegerKey.h>
#include <vtkInformationKeyLookup.h>
#include <vtkProperty.h>

#include <algorithm>

namespace lablight
{
namespace
{
template <class Key>
Key* labKey(const char* name)
{
  return Key::SafeDownCast(vtkInformationKeyLookup::Find(name, "vtkLabShading"));
}
}

void setLabShininess(vtkProperty* property, double shininess)
{
  constexpr double vtkMaxSpecularPower = 128; // vtkProperty's clamp
  property->SetSpecularPower(std::min(shininess, vtkMaxSpecularPower));
  if (auto* key = labKey<vtkInformationDoubleKey>("SHININESS"))
  {
    property->GetInformation()->Set(key, shininess);
  }
}

void setLabEmission(vtkProperty* property, const double emission[3])
{
  if (auto* key = labKey<vtkInformationDoubleVectorKey>("EMISSION"))
  {
    property->GetInformation()->Set(key, emission, 3);
  }
}

void setLabLinearFactors(vtkProperty* property)
{
  if (auto* key = labKey<vtkInformationIntegerKey>("LINEAR_FACTORS"))
  {
    property->GetInformation()->Set(key, 1);
  }
}
}
