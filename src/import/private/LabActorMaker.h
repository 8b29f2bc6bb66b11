// The actor of one material: its mesh, and the MTL's values and maps on its vtkProperty
// under the lab's sampler names (each image read once for the whole import).
#ifndef LabActorMaker_h
#define LabActorMaker_h

#include "LabMapCache.h"
#include "LabMtl.h"
#include "LabObjDiagnostics.h"

#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>

class vtkActor;
class vtkPolyData;
class vtkTexture;

namespace lablight::obj
{
class ActorMaker
{
public:
  /// Problems with maps go to `diagnostics`; `texturePath` (may be null) is a second
  /// place to look for them; `rules` limit which maps are read.
  ActorMaker(Diagnostics& diagnostics, const char* texturePath, MapRules rules);

  vtkSmartPointer<vtkActor> make(vtkPolyData* mesh, const Material& material);

private:
  /// Whether `map` can be drawn as the mesh's normal or height map (texture coordinates and
  /// normals), with one warning when not; gives the mesh its tangents.
  bool readyForNormalMap(
    vtkPolyData* mesh, vtkTexture* map, const std::string& material, const char* key, const std::string& name);
  vtkTexture* map(const std::string& material, const char* key, const std::string& name,
    const std::filesystem::path& folder, const tinyobj::texture_option_t& options);

  Diagnostics& Report;
  std::filesystem::path TexturePath;
  MapCache Maps;
};
}

#endif
