#include "LabFileChecks.h"

#include "LabPlyHeader.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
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
  const PlyHeader header = readPlyHeader(text);
  if (!header.problem.empty())
  {
    return header.problem;
  }
  const std::string& format = header.format;
  const std::vector<PlyElement>& elements = header.elements;
  if (format == "binary_little_endian" || format == "binary_big_endian")
  {
    return binaryBodyProblem(text, header.body, elements, format == "binary_big_endian");
  }
  if (format != "ascii")
  {
    return "unknown format '" + format + "'";
  }
  std::uint64_t lines = 0;
  for (size_t at = header.body; at < text.size();)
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
}
