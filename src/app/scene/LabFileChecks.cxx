#include "LabFileChecks.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

namespace lablight
{
namespace
{
std::string readAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct PlyProperty
{
  int size = 0;      // bytes of a value, or of a list's items
  int countSize = 0; // a list's count, 0 for a single value
};

struct PlyElement
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

int plyTypeSize(const std::string& type)
{
  static const std::map<std::string, int> sizes{ { "char", 1 }, { "uchar", 1 }, { "int8", 1 }, { "uint8", 1 },
    { "short", 2 }, { "ushort", 2 }, { "int16", 2 }, { "uint16", 2 }, { "int", 4 }, { "uint", 4 }, { "int32", 4 },
    { "uint32", 4 }, { "float", 4 }, { "float32", 4 }, { "double", 8 }, { "float64", 8 } };
  const auto found = sizes.find(type);
  return found == sizes.end() ? 0 : found->second;
}

std::uint64_t readCount(const char* at, int size, bool bigEndian)
{
  std::uint64_t value = 0;
  for (int i = 0; i < size; ++i)
  {
    const int byte = bigEndian ? i : size - 1 - i;
    value = (value << 8) | static_cast<unsigned char>(at[byte]);
  }
  return value;
}

// The binary body from `offset` holds every element the header declares.
std::string binaryBodyProblem(
  const std::string& text, size_t offset, const std::vector<PlyElement>& elements, bool bigEndian)
{
  const std::uint64_t size = text.size();
  std::uint64_t at = offset;
  for (const PlyElement& element : elements)
  {
    std::uint64_t fixed = 0;
    bool lists = false;
    for (const PlyProperty& property : element.properties)
    {
      fixed += property.countSize ? 0 : property.size;
      lists = lists || property.countSize;
    }
    const std::string shortBody =
      "the body ends before the " + std::to_string(element.count) + " '" + element.name + "' the header declares";
    if (!lists)
    {
      if (fixed && element.count > (size - at) / fixed)
      {
        return shortBody;
      }
      at += element.count * fixed;
      continue;
    }
    for (std::uint64_t i = 0; i < element.count; ++i)
    {
      for (const PlyProperty& property : element.properties)
      {
        const std::uint64_t need = property.countSize ? property.countSize : property.size;
        if (need > size - at)
        {
          return shortBody;
        }
        if (property.countSize)
        {
          const std::uint64_t items = readCount(text.data() + at, property.countSize, bigEndian);
          at += property.countSize;
          if (items > (size - at) / property.size)
          {
            return shortBody;
          }
          at += items * property.size;
        }
        else
        {
          at += property.size;
        }
      }
    }
  }
  return {};
}
}

std::string stlProblem(const std::string& path)
{
  const std::string text = readAll(path);
  const bool ascii = text.compare(0, 5, "solid") == 0;
  if (text.size() < 84)
  {
    return ascii ? std::string() : "too short for an STL file (" + std::to_string(text.size()) + " bytes)";
  }
  const std::uint64_t triangles = readCount(text.data() + 80, 4, false);
  const std::uint64_t declared = 84 + 50 * triangles;
  if (declared == text.size() || (ascii && text.find("facet") != std::string::npos))
  {
    return {}; // binary as declared, or ASCII (whose first word is "solid")
  }
  if (declared > text.size())
  {
    return std::string(ascii ? "" : "neither ASCII (which begins with 'solid') nor binary: ") + "its header declares " +
      std::to_string(triangles) + " triangles, the file holds " + std::to_string((text.size() - 84) / 50);
  }
  return {};
}

std::string plyProblem(const std::string& path)
{
  const std::string text = readAll(path);
  const size_t end = text.find("end_header");
  if (text.compare(0, 3, "ply") != 0 || end == std::string::npos)
  {
    return "not a PLY file (no 'ply' ... 'end_header' header)";
  }
  const size_t body = text.find('\n', end);
  std::istringstream header(text.substr(0, end));
  std::vector<PlyElement> elements;
  std::string format;
  for (std::string line; std::getline(header, line);)
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format")
    {
      words >> format;
    }
    else if (keyword == "element")
    {
      PlyElement element;
      long double count = -1;
      if (!(words >> element.name >> count) || count < 0 || count > 1e18)
      {
        return "bad header line '" + line + "'";
      }
      element.count = static_cast<std::uint64_t>(count);
      elements.push_back(element);
    }
    else if (keyword == "property")
    {
      std::string type;
      words >> type;
      PlyProperty property;
      if (type == "list")
      {
        std::string countType;
        words >> countType >> type;
        property.countSize = plyTypeSize(countType);
        if (!property.countSize)
        {
          return "bad header line '" + line + "'";
        }
      }
      property.size = plyTypeSize(type);
      if (!property.size || elements.empty())
      {
        return "bad header line '" + line + "'";
      }
      elements.back().properties.push_back(property);
    }
  }
  if (body == std::string::npos)
  {
    return "the body is missing";
  }
  if (format == "binary_little_endian" || format == "binary_big_endian")
  {
    return binaryBodyProblem(text, body + 1, elements, format == "binary_big_endian");
  }
  if (format != "ascii")
  {
    return "unknown format '" + format + "'";
  }
  std::uint64_t lines = 0;
  for (size_t at = body + 1; at < text.size();)
  {
    const size_t next = text.find('\n', at);
    const size_t stop = next == std::string::npos ? text.size() : next;
    lines += text.find_first_not_of(" \t\r", at) < stop;
    at = stop + 1;
  }
  std::uint64_t declared = 0;
  for (const PlyElement& element : elements)
  {
    declared += element.count;
  }
  return lines < declared
    ? "the body has " + std::to_string(lines) + " lines, the header declares " + std::to_string(declared) + " elements"
    : std::string();
}

bool plyHasFloatColours(const std::string& path)
{
  const std::string text = readAll(path);
  const std::string header = text.substr(0, text.find("end_header"));
  for (const char* type : { "float", "float32", "double", "float64" })
  {
    if (header.find(std::string("property ") + type + " red") != std::string::npos)
    {
      return true;
    }
  }
  return false;
}
}
