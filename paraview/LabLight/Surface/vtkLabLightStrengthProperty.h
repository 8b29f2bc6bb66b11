// vtkLabLightStrengthProperty: the server side of a Light proxy's LabAmbient and LabSpecular.
//
// ParaView's lights are vtkPVLights, with no ambient or specular strength of the lab's; a
// vtkLight keeps them in its information instead (vtkLabLight::AMBIENT_STRENGTH and
// SPECULAR_STRENGTH), which no command of the light sets. This property, named by the XML's
// si_class, puts its one value there: its `command` names the key, AMBIENT_STRENGTH or
// SPECULAR_STRENGTH.
#ifndef vtkLabLightStrengthProperty_h
#define vtkLabLightStrengthProperty_h

#include "LabLightParaViewModule.h"

#include <vtkSIProperty.h>

class vtkInformationDoubleKey;

class LABLIGHTPARAVIEW_EXPORT vtkLabLightStrengthProperty : public vtkSIProperty
{
public:
  static vtkLabLightStrengthProperty* New();
  vtkTypeMacro(vtkLabLightStrengthProperty, vtkSIProperty);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkLabLightStrengthProperty() = default;
  ~vtkLabLightStrengthProperty() override = default;

  bool ReadXMLAttributes(vtkSIProxy* proxy, vtkPVXMLElement* element) override;
  bool Push(vtkSMMessage* message, int offset) override;

private:
  vtkLabLightStrengthProperty(const vtkLabLightStrengthProperty&) = delete;
  void operator=(const vtkLabLightStrengthProperty&) = delete;

  vtkInformationDoubleKey* Key = nullptr;
};

#endif
