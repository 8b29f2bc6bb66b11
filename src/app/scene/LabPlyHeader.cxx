#include "LabPlyHeader.h"

#include <map>
#include <sstream>

namespace lablight
{
int plyTypeSize(const std::string& type)
{
  static const std::map<std::string, int> sizes{ { "char", 1 }, { "uchar", 1 }, { "int8", 1 }, { "uint8", 1 },
    { "short", 2 }, { "ushort", 2 }, { "int16", 2 }, { "uint16", 2 }, { "int", 4 }, { "uint", 4 }, { "int32", 4 },
    { "uint32", 4 }, { "float", 4 }, { "float32", 4 }, { "double", 8 }, { "float64", 8 } };
  const auto found = sizes.find(type);
  return found == sizes.end() ? 0 : found->second;
}

PlyHeader readPlyHeader(const std::string& text)
{
  PlyHeader header;
  const size_t end = text.find("end_header");
  if (text.compare(0, 3, "ply") != 0 || end == std::string::npos)
  {
    header.problem = "not a PLY file (no 'ply' ... 'end_header' header)";
    return header;
  }
  const size_t body = text.find('\n', end);
  std::istringstream lines(text.substr(0, end));
  for (std::string line; std::getline(lines, line);)
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format")
    {
      words >> header.format;
    }
    else if (keyword == "element")
    {
      PlyElement element;
      long double count = -1;
      if (!(words >> element.name >> count) || count < 0 || count > 1e18)
      {
        header.problem = "bad header line '" + line + "'";
        return header;
      }
      element.count = static_cast<std::uint64_t>(count);
      header.elements.push_back(element);
    }
    else if (keyword == "property")
    {
      PlyProperty property;
      words >> property.type;
      if (property.type == "list")
      {
        words >> property.countType >> property.type;
        property.countSize = plyTypeSize(property.countType);
        if (!property.countSize)
        {
          header.problem = "bad header line '" + line + "'";
          return header;
        }
      }
      words >> property.name;
      property.size = plyTypeSize(property.type);
      if (!property.size || header.elements.empty())
      {
        header.problem = "bad header line '" + line + "'";
        return header;
      }
      header.elements.back().properties.push_back(property);
    }
  }
  if (body == std::string::npos)
  {
    header.problem = "the body is missing";
    return header;
  }
  header.body = body + 1;
  return header;
}
}
