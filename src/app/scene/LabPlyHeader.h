// A PLY file's header: its format, and each element's count and properties.
#ifndef LabPlyHeader_h
#define LabPlyHeader_h

#include <cstdint>
#include <string>
#include <vector>

namespace lablight
{
struct PlyProperty
{
  std::string name;
  std::string type;      // a value's, or a list's items'
  std::string countType; // a list's count, empty for a single value
  int size = 0;          // bytes of a value, or of a list's items
  int countSize = 0;     // bytes of a list's count, 0 for a single value
};

struct PlyElement
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader
{
  std::string format; // ascii, binary_little_endian or binary_big_endian (not checked here)
  std::vector<PlyElement> elements;
  size_t body = 0;     // where the body begins in the file's text
  std::string problem; // why there is no such header ("bad header line '...'"), or empty
};

/// The header of a PLY file's whole text.
PlyHeader readPlyHeader(const std::string& text);

/// The bytes of a PLY type's value ("float": 4), 0 for an unknown type.
int plyTypeSize(const std::string& type);
}

#endif
