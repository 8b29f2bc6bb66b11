#include "LabPlyColours.h"

#include "LabPlyHeader.h"

#include <vtkDataSet.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace lablight
{
namespace
{
bool isFloat(const std::string& type)
{
  return type == "float" || type == "float32" || type == "double" || type == "float64";
}

// Reads one binary value of `type` at `at` (bounds checked by the caller) as a double.
double binaryValue(const char* at, const std::string& type, bool bigEndian)
{
  const int size = plyTypeSize(type);
  unsigned char bytes[8];
  for (int i = 0; i < size; ++i)
  {
    bytes[i] = static_cast<unsigned char>(at[bigEndian ? size - 1 - i : i]); // little-endian host
  }
  const bool isSigned = type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" ||
    type == "int32";
  if (isFloat(type))
  {
    if (size == 4)
    {
      float f;
      std::memcpy(&f, bytes, 4);
      return f;
    }
    double d;
    std::memcpy(&d, bytes, 8);
    return d;
  }
  std::uint64_t value = 0;
  for (int i = size - 1; i >= 0; --i)
  {
    value = (value << 8) | bytes[i];
  }
  if (isSigned && size < 8 && (value >> (size * 8 - 1)) & 1)
  {
    return double(value) - std::ldexp(1.0, size * 8);
  }
  return double(value);
}

// Reads every element in order, each value through `visit(element, item, property, value)`.
template <class Visit>
bool readBody(const std::string& text, size_t body, const std::string& format, const std::vector<PlyElement>& elements,
  Visit visit)
{
  if (format == "ascii")
  {
    std::istringstream in(text.substr(body));
    for (const PlyElement& element : elements)
    {
      for (std::uint64_t item = 0; item < element.count; ++item)
      {
        for (size_t p = 0; p < element.properties.size(); ++p)
        {
          const PlyProperty& property = element.properties[p];
          double count = 1;
          if (!property.countType.empty() && !(in >> count))
          {
            return false;
          }
          for (double i = 0; i < count; ++i)
          {
            double v;
            if (!(in >> v))
            {
              return false;
            }
            visit(element, item, p, v);
          }
        }
      }
    }
    return true;
  }
  const bool bigEndian = format == "binary_big_endian";
  size_t at = body;
  const auto read = [&](const std::string& type, double& v)
  {
    const size_t size = plyTypeSize(type);
    if (at + size > text.size())
    {
      return false;
    }
    v = binaryValue(text.data() + at, type, bigEndian);
    at += size;
    return true;
  };
  for (const PlyElement& element : elements)
  {
    for (std::uint64_t item = 0; item < element.count; ++item)
    {
      for (size_t p = 0; p < element.properties.size(); ++p)
      {
        const PlyProperty& property = element.properties[p];
        double count = 1;
        if (!property.countType.empty() && !read(property.countType, count))
        {
          return false;
        }
        for (double i = 0; i < count; ++i)
        {
          double v;
          if (!read(property.type, v))
          {
            return false;
          }
          visit(element, item, p, v);
        }
      }
    }
  }
  return true;
}
}

std::vector<double> plyFloatColours(const std::string& path, int& components)
{
  std::ifstream file(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const PlyHeader header = readPlyHeader(text);
  if (!header.problem.empty())
  {
    return {};
  }
  const std::vector<PlyElement>& elements = header.elements;
  // The channels' places among the vertex's properties, where they are floats.
  const auto vertex = std::find_if(elements.begin(), elements.end(), [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == elements.end())
  {
    return {};
  }
  std::map<size_t, int> channels;
  for (const auto& [name, channel] : { std::pair{ "red", 0 }, std::pair{ "green", 1 }, std::pair{ "blue", 2 },
         std::pair{ "alpha", 3 } })
  {
    for (size_t p = 0; p < vertex->properties.size(); ++p)
    {
      const PlyProperty& property = vertex->properties[p];
      if (property.name == name && property.countType.empty() && isFloat(property.type))
      {
        channels[p] = channel;
      }
    }
  }
  components = channels.count(3) ? 4 : 3;
  if (channels.size() != size_t(components))
  {
    return {};
  }
  std::vector<double> colours(vertex->count * components);
  const bool read = readBody(text, header.body, header.format, elements,
    [&](const PlyElement& element, std::uint64_t item, size_t p, double v)
    {
      const auto channel = channels.find(p);
      if (&element == &*vertex && channel != channels.end())
      {
        colours[item * components + channel->second] = v;
      }
    });
  return read ? colours : std::vector<double>{};
}

void setPlyFloatColours(vtkDataSet* data, const std::vector<double>& colours, int components)
{
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetScalars());
  if (!bytes || bytes->GetNumberOfComponents() != components ||
    size_t(bytes->GetNumberOfValues()) != colours.size())
  {
    return;
  }
  for (size_t i = 0; i < colours.size(); ++i)
  {
    bytes->SetValue(vtkIdType(i), static_cast<unsigned char>(std::lround(std::clamp(colours[i], 0.0, 1.0) * 255.0)));
  }
}
}
