#include "vtkLabLightStrengthProperty.h"

#include "vtkLabLight.h"

#include <vtkInformation.h>
#include <vtkInformationDoubleKey.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkSMMessage.h>

#include <cstring>

vtkStandardNewMacro(vtkLabLightStrengthProperty);

void vtkLabLightStrengthProperty::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Key: " << (this->Key ? this->Key->GetName() : "(none)") << "\n";
}

bool vtkLabLightStrengthProperty::ReadXMLAttributes(vtkSIProxy* proxy, vtkPVXMLElement* element)
{
  if (!this->Superclass::ReadXMLAttributes(proxy, element))
  {
    return false;
  }
  const char* command = this->GetCommand() ? this->GetCommand() : "";
  for (vtkInformationDoubleKey* key : { vtkLabLight::AMBIENT_STRENGTH(), vtkLabLight::SPECULAR_STRENGTH() })
  {
    if (std::strcmp(command, key->GetName()) == 0)
    {
      this->Key = key;
    }
  }
  if (!this->Key)
  {
    vtkErrorMacro(<< "property " << this->GetXMLName() << ": command \"" << command
                  << "\" is neither AMBIENT_STRENGTH nor SPECULAR_STRENGTH");
  }
  return this->Key != nullptr;
}

bool vtkLabLightStrengthProperty::Push(vtkSMMessage* message, int offset)
{
  const paraview_protobuf::Variant& value =
    message->GetExtension(paraview_protobuf::ProxyState::property, offset).value();
  auto* light = vtkLight::SafeDownCast(this->GetVTKObject());
  if (!light || value.float64_size() != 1)
  {
    vtkErrorMacro(<< "property " << this->GetXMLName() << ": needs one number and a vtkLight");
    return false;
  }
  this->SaveValueToCache(message, offset);
  if (!light->GetInformation())
  {
    vtkNew<vtkInformation> information;
    light->SetInformation(information);
  }
  light->GetInformation()->Set(this->Key, value.float64(0));
  light->Modified();
  return true;
}
