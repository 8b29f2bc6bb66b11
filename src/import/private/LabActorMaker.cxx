#include "LabActorMaker.h"

#include "LabHeightMap.h"
#include "LabTangents.h"
#include "vtkLabShading.h"

#include <vtkActor.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTexture.h>

#include <algorithm>
#include <cstring>
#include <utility>

namespace fs = std::filesystem;

namespace lablight::obj
{
namespace
{
struct MapSlot
{
  const char* key;     // how MTL files write it
  const char* sampler; // the property texture name
  std::string tinyobj::material_t::*file;
  tinyobj::texture_option_t tinyobj::material_t::*options;
};

// The maps the lab's shading reads (lab8-lighting.md), under its sampler names.
const MapSlot mapSlots[] = {
  { "map_Kd", "diffuseTexture", &tinyobj::material_t::diffuse_texname, &tinyobj::material_t::diffuse_texopt },
  { "map_Ks", "specularTexture", &tinyobj::material_t::specular_texname, &tinyobj::material_t::specular_texopt },
  // "normalTex": the name VTK's polydata mapper draws a normal map from, for any lighting.
  { "bump", "normalTex", &tinyobj::material_t::bump_texname, &tinyobj::material_t::bump_texopt },
  { "norm", "normalTex", &tinyobj::material_t::normal_texname, &tinyobj::material_t::normal_texopt },
  { "map_Ke", "emissiveTexture", &tinyobj::material_t::emissive_texname, &tinyobj::material_t::emissive_texopt },
  { "map_d", "alphaTexture", &tinyobj::material_t::alpha_texname, &tinyobj::material_t::alpha_texopt },
};

// The lab's values that vtkProperty cannot hold.
void setLabValues(vtkProperty* property, const tinyobj::material_t& values)
{
  vtkLabShading::SetShininess(property, values.shininess);
  const double emission[3] = { values.emission[0], values.emission[1], values.emission[2] };
  vtkLabShading::SetEmission(property, emission);
}
}

ActorMaker::ActorMaker(Diagnostics& diagnostics, const char* texturePath, MapRules rules)
  : Report(diagnostics)
  , TexturePath(texturePath ? texturePath : "")
  , Maps(std::move(rules))
{
}

vtkSmartPointer<vtkActor> ActorMaker::make(vtkPolyData* mesh, const Material& material)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  const tinyobj::material_t& values = material.values;
  vtkProperty* property = actor->GetProperty();
  property->SetMaterialName(values.name.c_str());
  property->SetDiffuseColor(values.diffuse[0], values.diffuse[1], values.diffuse[2]);
  property->SetSpecularColor(values.specular[0], values.specular[1], values.specular[2]);
  property->SetSpecular(values.illum == illumNoSpecular ? 0.0 : 1.0); // VTK's default 0 would scale Ks away
  if (values.illum == illumUnlit)
  {
    property->LightingOff(); // VTK's unlit colour: Kd x diffuse map, in any colour space
  }
  setLabValues(property, values);
  property->SetOpacity(values.dissolve);
  if (values.dissolve >= 1)
  {
    actor->ForceOpaqueOn(); // a diffuse map's alpha must not send an opaque material to VTK's translucent pass
  }
  property->SetEmissiveFactor(values.emission[0], values.emission[1], values.emission[2]);
  for (const MapSlot& slot : mapSlots)
  {
    const std::string& name = values.*slot.file;
    if (name.empty() || property->GetTexture(slot.sampler))
    {
      continue;
    }
    vtkSmartPointer<vtkTexture> texture = this->map(values.name, slot.key, name, material.folder, values.*slot.options);
    const bool normalMap = std::strcmp(slot.sampler, "normalTex") == 0;
    if (texture && normalMap && !this->readyForNormalMap(mesh, texture, values.name, slot.key, name))
    {
      continue;
    }
    if (texture && normalMap)
    {
      const double bm = (values.*slot.options).bump_multiplier;
      auto* image = vtkImageData::SafeDownCast(texture->GetInput());
      if (image->GetNumberOfScalarComponents() < 3) // a height map: the normal map it stands for
      {
        auto converted = vtkSmartPointer<vtkTexture>::New();
        converted->SetInputData(normalMapOfHeights(image, bm));
        converted->SetInterpolate(texture->GetInterpolate());
        converted->SetMipmap(texture->GetMipmap());
        converted->SetRepeat(texture->GetRepeat());
        converted->SetEdgeClamp(texture->GetEdgeClamp());
        converted->SetTransform(texture->GetTransform());
        texture = converted;
      }
      else
      {
        property->SetNormalScale(bm); // -bm on a normal map's x and y
      }
    }
    if (texture)
    {
      property->SetTexture(slot.sampler, texture);
      if (slot.file == &tinyobj::material_t::diffuse_texname)
      {
        actor->SetTexture(texture); // what plain VTK shading multiplies in
      }
    }
  }
  return actor;
}

bool ActorMaker::readyForNormalMap(
  vtkPolyData* mesh, vtkTexture* map, const std::string& material, const char* key, const std::string& name)
{
  const std::string where = "material '" + material + "': " + key + " '" + name + "' ";
  if (!vtkImageData::SafeDownCast(map->GetInput()))
  {
    return false;
  }
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  if (!tcoords || tcoords->GetNumberOfComponents() != 2 || !mesh->GetPointData()->GetNormals())
  {
    this->Report.warning(0, where + "needs texture coordinates and vertex normals; the geometric normal is used");
    return false;
  }
  if (!mesh->GetPointData()->GetTangents()) // once per mesh, which all its copies share
  {
    addPointTangents(mesh);
  }
  return true;
}

vtkTexture* ActorMaker::map(const std::string& material, const char* key, const std::string& name,
  const fs::path& folder, const tinyobj::texture_option_t& options)
{
  const std::string where = "material '" + material + "': " + key + " '" + name + "' ";
  const fs::path file = findMap(name, folder, this->TexturePath);
  if (file.empty())
  {
    this->Report.warning(0, where + "not found; the material keeps its colours");
    return nullptr;
  }
  std::string why;
  vtkTexture* texture = this->Maps.texture(file, options, why);
  if (!texture)
  {
    this->Report.warning(0, where + why + "; the material keeps its colours");
  }
  return texture;
}
}
