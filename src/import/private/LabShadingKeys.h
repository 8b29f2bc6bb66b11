// The lab's material values that vtkProperty cannot hold, in vtkLabShading's information
// keys. Looked up by name: LabLight::Import does not link LabLight::Shading, which reads them
// (without it loaded, only vtkProperty's own values are set).
#ifndef LabShadingKeys_h
#define LabShadingKeys_h

class vtkProperty;

namespace lablight
{
/// Ns as given (SHININESS), and SpecularPower up to vtkProperty's 128.
void setLabShininess(vtkProperty* property, double shininess);
/// Ke (EMISSION).
void setLabEmission(vtkProperty* property, const double emission[3]);
/// The property's colours are linear, as glTF's factors are (LINEAR_FACTORS).
void setLabLinearFactors(vtkProperty* property);
}

#endif
