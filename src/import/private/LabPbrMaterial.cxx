#include "LabPbrMaterial.h"

#include "vtkLabShading.h"

#include <vtkActor.h>
#include <vtkProperty.h>
#include <vtkTexture.h>

#include <algorithm>
#include <cmath>

namespace lablight
{
namespace
{
// The property's texture of VTK's PBR name under the lab's name, read as stored.
void renameMap(vtkProperty* property, const char* pbrName, const char* labName)
{
  vtkTexture* map = property->GetTexture(pbrName);
  if (!map)
  {
    return;
  }
  map->UseSRGBColorSpaceOff();
  property->SetTexture(labName, map);
  property->RemoveTexture(pbrName);
}
}

void labMaterialFromPbr(vtkActor* actor)
{
  vtkProperty* property = actor->GetProperty();
  if (property->GetInterpolation() != VTK_PBR)
  {
    return;
  }
  property->SetInterpolationToPhong();
  const double* base = property->GetColor();
  const double metallic = property->GetMetallic();
  double specular[3];
  for (int c = 0; c < 3; ++c)
  {
    specular[c] = 0.04 + (base[c] - 0.04) * metallic;
  }
  property->SetDiffuseColor(base[0], base[1], base[2]);
  property->SetDiffuse(1.0);
  property->SetSpecularColor(specular);
  property->SetSpecular(1.0);
  const double roughness = std::max(property->GetRoughness(), 0.01);
  vtkLabShading::SetShininess(property, std::clamp(2.0 / std::pow(roughness, 4.0) - 2.0, 1.0, 1000.0));
  vtkLabShading::SetEmission(property, property->GetEmissiveFactor()); // vtkGLTFImporter's: glTF's, default 0
  vtkLabShading::SetLinearFactors(property, true);
  renameMap(property, "albedoTex", "diffuseTexture");
  renameMap(property, "emissiveTex", "emissiveTexture");
  property->RemoveTexture("materialTex");
}
}
