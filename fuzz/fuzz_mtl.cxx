// libFuzzer target: MTL reading, lablight::obj::readMtl (tinyobjloader and the key scan),
// on the fuzzed bytes written to a file, then findMap on every map it names.
#include "LabFuzzFiles.h"
#include "LabMtl.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::filesystem::path file = labfuzz::writeFile("fuzz.mtl", labfuzz::bytesOf(data, size));
  std::map<std::string, lablight::obj::Material> materials;
  lablight::obj::Diagnostics diagnostics;
  diagnostics.setFile("fuzz.mtl");
  lablight::obj::readMtl(file, materials, diagnostics);
  for (const auto& named : materials)
  {
    const tinyobj::material_t& values = named.second.values;
    for (const std::string* map : { &values.diffuse_texname, &values.specular_texname, &values.bump_texname,
           &values.normal_texname, &values.emissive_texname })
    {
      if (!map->empty())
      {
        lablight::obj::findMap(*map, named.second.folder, labfuzz::folder() / "textures");
      }
    }
  }
  return 0;
}
