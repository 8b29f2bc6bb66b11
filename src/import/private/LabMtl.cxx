#include "LabMtl.h"

#include "LabMappedFile.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace lablight::obj
{
namespace
{
// The keys tinyobjloader reads; any other is reported as skipped.
const std::set<std::string> knownKeys = { "newmtl", "Ka", "Kd", "Ks", "Ke", "Kt", "Tf", "Ns", "Ni", "d", "Tr", "illum",
  "map_Ka", "map_Kd", "map_Ks", "map_Ns", "map_d", "map_Ke", "map_Bump", "map_bump", "bump", "norm", "disp", "refl",
  "Pr", "Pm", "Ps", "Pc", "Pcr", "aniso", "anisor", "map_Pr", "map_Pm", "map_Ps" };

/// Which materials gave Kd, Ks, Ns and illum (tinyobjloader fills absent values with 0.6 or
/// 0), and a detail for every key it skips.
struct Given
{
  std::vector<std::string> names; // each newmtl's, trimmed, in order: the lab's reading
  std::set<std::string> kd;
  std::set<std::string> ks;
  std::set<std::string> ns;
  std::set<std::string> illum;
};

std::string trimmed(const std::string& text)
{
  const size_t first = text.find_first_not_of(" \t\r");
  return first == std::string::npos ? std::string() : text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

Given scanKeys(const std::string& text, Diagnostics& diagnostics)
{
  Given given;
  std::istringstream in(text);
  std::string line;
  std::string material;
  for (long number = 1; std::getline(in, line); ++number)
  {
    std::istringstream words(line);
    std::string key;
    if (!(words >> key) || key[0] == '#')
    {
      continue;
    }
    if (key == "newmtl")
    {
      material = trimmed(line.substr(line.find("newmtl") + 6));
      if (!material.empty()) // tinyobjloader makes no material of a nameless newmtl
      {
        given.names.push_back(material);
      }
    }
    else if (key == "Kd")
    {
      given.kd.insert(material);
    }
    else if (key == "Ks")
    {
      given.ks.insert(material);
    }
    else if (key == "Ns")
    {
      given.ns.insert(material);
    }
    else if (key == "illum")
    {
      given.illum.insert(material);
    }
    else if (knownKeys.count(key) == 0)
    {
      diagnostics.detail(number, "'" + key + "' skipped");
    }
  }
  return given;
}

bool sameIgnoringCase(const std::string& a, const std::string& b)
{
  return a.size() == b.size() &&
    std::equal(a.begin(), a.end(), b.begin(),
      [](char x, char y)
      { return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y)); });
}

fs::path findIn(const fs::path& folder, const fs::path& relative)
{
  std::error_code error;
  const fs::path exact = folder / relative;
  if (fs::is_regular_file(exact, error))
  {
    return exact;
  }
  const fs::path parent = exact.parent_path();
  const std::string wanted = exact.filename().string();
  for (fs::directory_iterator it(parent, error), end; !error && it != end; it.increment(error))
  {
    if (sameIgnoringCase(it->path().filename().string(), wanted) && it->is_regular_file(error))
    {
      return it->path();
    }
  }
  return {};
}
}

Material defaultMaterial(const std::string& name)
{
  Material material;
  std::istringstream none;
  std::map<std::string, int> names;
  std::vector<tinyobj::material_t> parsed;
  std::string ignored;
  tinyobj::LoadMtl(&names, &parsed, &none, &ignored, &ignored); // its defaults for every field
  material.values = parsed.empty() ? tinyobj::material_t() : parsed.front();
  material.values.name = name;
  std::fill(material.values.diffuse, material.values.diffuse + 3, 1.0f);
  std::fill(material.values.specular, material.values.specular + 3, 1.0f);
  material.values.shininess = defaultShininess;
  material.values.dissolve = 1;
  material.values.illum = illumLit;
  return material;
}

bool readMtl(const fs::path& file, std::map<std::string, Material>& materials, Diagnostics& diagnostics)
{
  MappedFile mapped;
  if (std::string why = mapped.open(file); !why.empty())
  {
    diagnostics.warning(0, "MTL file '" + file.string() + "' " + why + "; default material");
    return false;
  }
  const std::string text(mapped.text());
  if (text.find('\0') != std::string::npos)
  {
    diagnostics.warning(0, "MTL file '" + file.string() + "' is not a text file; default material");
    return false;
  }
  Diagnostics mtl;
  mtl.setFile(file.filename().string());
  const Given given = scanKeys(text, mtl);
  std::istringstream in(text);
  std::map<std::string, int> names;
  std::vector<tinyobj::material_t> parsed;
  std::string warning;
  std::string error;
  tinyobj::LoadMtl(&names, &parsed, &in, &warning, &error);
  std::istringstream warnings(warning + error);
  for (std::string line; std::getline(warnings, line);)
  {
    mtl.warning(0, line);
  }
  // tinyobjloader reads names with spaces differently in 2.0.0~rc10 (bookworm) and rc13
  // (trixie): the names are the lab's own reading of each material's newmtl.
  for (size_t i = 0; i < parsed.size() && parsed.size() == given.names.size(); ++i)
  {
    parsed[i].name = given.names[i];
  }
  for (tinyobj::material_t& values : parsed)
  {
    if (given.kd.count(values.name) == 0)
    {
      std::fill(values.diffuse, values.diffuse + 3, 1.0f); // the contract's Kd: a map shows as it is
    }
    if (given.ks.count(values.name) == 0)
    {
      std::fill(values.specular, values.specular + 3, 0.0f); // as tinyobjloader, assimp and OSPRay read it
    }
    if (given.ns.count(values.name) == 0)
    {
      values.shininess = defaultShininess;
    }
    if (given.illum.count(values.name) == 0)
    {
      values.illum = illumLit; // tinyobjloader's 0 would be unlit
    }
    materials[values.name] = { values, file.parent_path() };
  }
  diagnostics.absorb(mtl);
  return true;
}

fs::path findMap(const std::string& name, const fs::path& folder, const fs::path& texturePath)
{
  std::string portable = trimmed(name);
  std::replace(portable.begin(), portable.end(), '\\', '/');
  while (portable.rfind("./", 0) == 0)
  {
    portable.erase(0, 2);
  }
  if (portable.empty())
  {
    return {};
  }
  const fs::path relative(portable);
  std::error_code error;
  if (relative.is_absolute())
  {
    return fs::is_regular_file(relative, error) ? relative : fs::path();
  }
  fs::path found = findIn(folder.empty() ? fs::path(".") : folder, relative);
  if (found.empty() && !texturePath.empty())
  {
    found = findIn(texturePath, relative);
  }
  return found;
}
}
