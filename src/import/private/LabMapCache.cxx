#include "LabMapCache.h"

#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkTexture.h>
#include <vtkTransform.h>

#include <sstream>

namespace lablight::obj
{
namespace
{
vtkSmartPointer<vtkImageData> readImage(const std::string& file)
{
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(file.c_str()));
  if (!reader)
  {
    return nullptr;
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || image->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  return image;
}

bool transformed(const tinyobj::texture_option_t& options)
{
  for (int k = 0; k < 3; ++k)
  {
    if (options.scale[k] != 1 || options.origin_offset[k] != 0)
    {
      return true;
    }
  }
  return false;
}
}

vtkTexture* MapCache::texture(
  const std::filesystem::path& file, const tinyobj::texture_option_t& options, std::string& why)
{
  const std::string path = file.string();
  auto image = this->Images.find(path);
  if (image == this->Images.end())
  {
    image = this->Images.emplace(path, readImage(path)).first;
  }
  if (!image->second)
  {
    why = "cannot be read as an image";
    return nullptr;
  }
  std::ostringstream key;
  key << path << '|' << options.clamp;
  for (int k = 0; k < 3; ++k)
  {
    key << '|' << options.scale[k] << '|' << options.origin_offset[k];
  }
  vtkSmartPointer<vtkTexture>& texture = this->Textures[key.str()];
  if (!texture)
  {
    texture = vtkSmartPointer<vtkTexture>::New();
    texture->SetInputData(image->second);
    texture->InterpolateOn();
    texture->MipmapOn();
    texture->SetRepeat(!options.clamp);
    texture->SetEdgeClamp(options.clamp);
    if (transformed(options))
    {
      // OBJ's u' = s u + o, applied by VTK's mapper to the texture coordinates.
      vtkNew<vtkTransform> transform;
      transform->Translate(options.origin_offset[0], options.origin_offset[1], options.origin_offset[2]);
      transform->Scale(options.scale[0], options.scale[1], options.scale[2]);
      texture->SetTransform(transform);
    }
  }
  return texture;
}
}
