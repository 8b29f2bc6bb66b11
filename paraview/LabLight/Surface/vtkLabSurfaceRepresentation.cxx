#include "vtkLabSurfaceRepresentation.h"

#include "LabShading.h"
#include "vtkLabShading.h"

#include <vtkObjectFactory.h>
#include <vtkPVLODActor.h>
#include <vtkPVRenderView.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

vtkStandardNewMacro(vtkLabSurfaceRepresentation);

vtkLabSurfaceRepresentation::vtkLabSurfaceRepresentation() = default;

void vtkLabSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LabShadingModel: "
     << lablight::shadingModelName(static_cast<lablight::ShadingModel>(this->LabShadingModel)) << "\n";
  os << indent << "LabColorSpace: "
     << lablight::colorSpaceName(static_cast<lablight::ColorSpace>(this->LabColorSpace)) << "\n";
}

void vtkLabSurfaceRepresentation::SetLabShadingModel(int model)
{
  this->SetLookSetting(this->LabShadingModel, model, "LabShadingModel: 0 (Blinn-Phong) or 1 (Phong)");
}

void vtkLabSurfaceRepresentation::SetLabColorSpace(int space)
{
  this->SetLookSetting(this->LabColorSpace, space, "LabColorSpace: 0 (linear) or 1 (sRGB)");
}

void vtkLabSurfaceRepresentation::SetLookSetting(int& setting, int value, const char* choices)
{
  if (value != 0 && value != 1)
  {
    vtkErrorMacro(<< value << " refused; " << choices);
    return;
  }
  if (value != setting)
  {
    setting = value;
    this->UpdateLabLook();
  }
}

void vtkLabSurfaceRepresentation::SetSpecularPower(double power)
{
  vtkLabShading::SetShininess(this->Property, power);
  this->Modified();
}

bool vtkLabSurfaceRepresentation::AddToView(vtkView* view)
{
  auto* renderView = vtkPVRenderView::SafeDownCast(view);
  if (!renderView || !this->Superclass::AddToView(view))
  {
    return false;
  }
  lablight::attachLabShading(this->Actor, renderView->GetRenderer());
  this->UpdateLabLook();
  return true;
}

void vtkLabSurfaceRepresentation::UpdateLabLook()
{
  lablight::LabLook look;
  look.model = static_cast<lablight::ShadingModel>(this->LabShadingModel);
  look.colorSpace = static_cast<lablight::ColorSpace>(this->LabColorSpace);
  lablight::setLabLook(this->Actor, look); // false until the actor is in a view: AddToView sets it then
  this->Modified();
}
