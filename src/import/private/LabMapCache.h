// The textures of an import: each image file read once, and one vtkTexture per image
// and set of options, shared by every material that names them.
#ifndef LabMapCache_h
#define LabMapCache_h

#include "LabImageFile.h"

#include <tiny_obj_loader.h>

#include <vtkSmartPointer.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

class vtkImageData;
class vtkTexture;

namespace lablight::obj
{
/// Which maps may be read: at most `maxPixels` each, and only inside `root` when given.
struct MapRules
{
  std::int64_t maxPixels = 0;
  std::filesystem::path root; // empty: anywhere
};

class MapCache
{
public:
  explicit MapCache(MapRules rules);
  ~MapCache();
  MapCache(const MapCache&) = delete;
  MapCache& operator=(const MapCache&) = delete;

  /// The texture of this image file with these options (-s and -o become its
  /// transform, -clamp its edge clamping); null, with `why` set, when it cannot be read
  /// or the rules refuse it.
  vtkTexture* texture(const std::filesystem::path& file, const tinyobj::texture_option_t& options, std::string& why);

  size_t numberOfImages() const { return this->Images.size(); }

private:
  struct Image
  {
    vtkSmartPointer<vtkImageData> data; // null: unreadable or refused, as `why` says
    std::string why;
  };
  /// The file opened for reading, inside the root when there is one (in one step: nothing
  /// can be swapped between a check and the open); -1, with `why` set, when it cannot be.
  int open(const std::filesystem::path& file, std::string& why) const;

  MapRules Rules;
  std::filesystem::path Given; // the root as given, absolute, when given
  std::filesystem::path Root;  // the root with links resolved
  int RootFolder = -1;         // the root, open
  std::map<std::string, Image> Images;
  std::map<std::string, vtkSmartPointer<vtkTexture>> Textures;
};
}

#endif
