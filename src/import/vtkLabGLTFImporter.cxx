#include "vtkLabGLTFImporter.h"

#include "LabGltfTangentSigns.h"
#include "LabPbrMaterial.h"
#include "LabTangents.h"

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkGLTFDocumentLoader.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

vtkStandardNewMacro(vtkLabGLTFImporter);

namespace
{
using Loader = vtkGLTFDocumentLoader;

bool hasNormalMap(const Loader::Model& model, const Loader::Primitive& primitive)
{
  return primitive.Material >= 0 && primitive.Material < int(model.Materials.size()) &&
    model.Materials[primitive.Material].NormalTexture.Index >= 0;
}

// The texture of a glTF texture index, once per index; null where the file names no image.
vtkTexture* textureOf(const Loader::Model& model, int index, std::map<int, vtkSmartPointer<vtkTexture>>& made)
{
  if (index < 0 || index >= int(model.Textures.size()))
  {
    return nullptr;
  }
  if (auto found = made.find(index); found != made.end())
  {
    return found->second;
  }
  const Loader::Texture& gltf = model.Textures[index];
  if (gltf.Source < 0 || gltf.Source >= int(model.Images.size()) || !model.Images[gltf.Source].ImageData)
  {
    return nullptr;
  }
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetColorModeToDirectScalars();
  // vtkGLTFImporter's approximation of the sampler, for the textures it makes itself.
  if (gltf.Sampler >= 0 && gltf.Sampler < int(model.Samplers.size()))
  {
    using Filter = Loader::Sampler::FilterType;
    const Loader::Sampler& sampler = model.Samplers[gltf.Sampler];
    texture->SetMipmap(sampler.MinFilter != Filter::NEAREST && sampler.MinFilter != Filter::LINEAR);
    const bool clamped = sampler.WrapS == Loader::Sampler::WrapType::CLAMP_TO_EDGE ||
      sampler.WrapT == Loader::Sampler::WrapType::CLAMP_TO_EDGE;
    texture->SetRepeat(!clamped);
    texture->SetEdgeClamp(clamped);
    const auto linear = [](Filter f) { return f != Filter::NEAREST && f != Filter::NEAREST_MIPMAP_NEAREST; };
    texture->SetInterpolate(linear(sampler.MinFilter) || linear(sampler.MagFilter));
  }
  else
  {
    texture->MipmapOn();
    texture->InterpolateOn();
    texture->EdgeClampOn();
  }
  texture->SetInputData(model.Images[gltf.Source].ImageData);
  made[index] = texture;
  return texture;
}
}

void vtkLabGLTFImporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent); // vtkGLTFImporter's settings: none of its own
}

void vtkLabGLTFImporter::ImportActors(vtkRenderer* renderer)
{
  auto model = this->Loader ? this->Loader->GetInternalModel() : nullptr;
  if (!model)
  {
    this->Superclass::ImportActors(renderer);
    return;
  }
  for (Loader::Mesh& mesh : model->Meshes)
  {
    for (Loader::Primitive& primitive : mesh.Primitives)
    {
      vtkPointData* points = primitive.Geometry ? primitive.Geometry->GetPointData() : nullptr;
      if (!points || !hasNormalMap(*model, primitive))
      {
        continue;
      }
      if (points->GetTangents())
      {
        vtkSmartPointer<vtkFloatArray> signs = lablight::gltfBitangentSigns(*model, primitive);
        if (signs && signs->GetNumberOfTuples() == primitive.Geometry->GetNumberOfPoints())
        {
          points->AddArray(signs);
        }
      }
      else if (points->GetNormals() && points->GetTCoords())
      {
        lablight::obj::addPointTangents(primitive.Geometry, true);
      }
    }
  }
  this->Superclass::ImportActors(renderer);
  for (auto& [nodeId, actors] : this->Actors)
  {
    const Loader::Node& node = model->Nodes[nodeId];
    if (node.Mesh < 0) // vtkGLTFImporter keeps an empty entry for every node
    {
      continue;
    }
    const Loader::Mesh& mesh = model->Meshes[node.Mesh];
    for (size_t i = 0; i < actors.size() && i < mesh.Primitives.size(); ++i)
    {
      const int material = mesh.Primitives[i].Material;
      if (material < 0 || material >= int(model->Materials.size()))
      {
        continue;
      }
      const Loader::Material& gltf = model->Materials[material];
      vtkProperty* property = actors[i]->GetProperty();
      if (!property->GetTexture("emissiveTex"))
      {
        if (vtkTexture* map = textureOf(*model, gltf.EmissiveTexture.Index, this->Textures))
        {
          map->UseSRGBColorSpaceOn(); // as VTK's PBR code requires; labMaterialFromPbr reads it as stored
          property->SetEmissiveTexture(map);
        }
      }
      if (!property->GetTexture("normalTex"))
      {
        if (vtkTexture* map = textureOf(*model, gltf.NormalTexture.Index, this->Textures))
        {
          property->SetNormalTexture(map);
          property->SetNormalScale(gltf.NormalTextureScale);
        }
      }
      lablight::labMaterialFromPbr(actors[i]);
    }
  }
}

void vtkLabGLTFImporter::ImportLights(vtkRenderer* renderer)
{
  const int before = renderer->GetLights()->GetNumberOfItems();
  this->Superclass::ImportLights(renderer);
  vtkLightCollection* lights = renderer->GetLights();
  for (int i = before; i < lights->GetNumberOfItems(); ++i)
  {
    auto* light = vtkLight::SafeDownCast(lights->GetItemAsObject(i));
    light->SetPosition(0, 0, 0); // in the node's coordinates: its transform places it
    light->SetFocalPoint(0, 0, -1);
  }
}
