// Reading MTL files (with tinyobjloader) and finding the image files their maps name.
#ifndef LabMtl_h
#define LabMtl_h

#include "LabObjDiagnostics.h"

#include <tiny_obj_loader.h>

#include <filesystem>
#include <map>
#include <string>

namespace lablight::obj
{
/// The lab's defaults where an MTL gives no value (shared/lab8-lighting.md).
constexpr double defaultShininess = 32;
/// MTL illum: 0 is Kd alone, unlit; 1 has no specular term; 2 (and no illum) the whole formula.
constexpr int illumUnlit = 0;
constexpr int illumNoSpecular = 1;
constexpr int illumLit = 2;

struct Material
{
  tinyobj::material_t values;
  std::filesystem::path folder; // where its MTL file is: maps are relative to it
};

/// A material with no MTL to say otherwise: Kd = Ks = (1, 1, 1), Ns 32, d 1, illum 2.
Material defaultMaterial(const std::string& name);

/// Adds the materials of one MTL file (a later file's material wins over an earlier
/// one of the same name): no Kd is (1, 1, 1), no Ks 0, no Ns 32, no illum 2. False, with a
/// warning, when the file cannot be read.
bool readMtl(const std::filesystem::path& file, std::map<std::string, Material>& materials, Diagnostics& diagnostics);

/// The image file a map names, or an empty path when there is none. Looked for in
/// `folder` (then `texturePath`, when given): backslashes and `.\` prefixes as written
/// by Windows exporters, names with spaces, and a case-insensitive match.
std::filesystem::path findMap(
  const std::string& name, const std::filesystem::path& folder, const std::filesystem::path& texturePath);
}

#endif
