// The textures of an import: each image file read once, and one vtkTexture per image
// and set of options, shared by every material that names them.
#ifndef LabMapCache_h
#define LabMapCache_h

#include <tiny_obj_loader.h>

#include <vtkSmartPointer.h>

#include <filesystem>
#include <map>
#include <string>

class vtkImageData;
class vtkTexture;

namespace lablight::obj
{
class MapCache
{
public:
  /// The texture of this image file with these options (-s and -o become its
  /// transform, -clamp its edge clamping); null, with `why` set, when it cannot be read.
  vtkTexture* texture(const std::filesystem::path& file, const tinyobj::texture_option_t& options, std::string& why);

  size_t numberOfImages() const { return this->Images.size(); }

private:
  std::map<std::string, vtkSmartPointer<vtkImageData>> Images; // null: unreadable
  std::map<std::string, vtkSmartPointer<vtkTexture>> Textures;
};
}

#endif
