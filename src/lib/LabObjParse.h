// The OBJ text read into flat arrays, as the file numbers things: indices are resolved
// (negative ones included) and checked, but nothing is merged or triangulated yet.
#ifndef LabObjParse_h
#define LabObjParse_h

#include "LabObjDiagnostics.h"

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace lablight::obj
{
/// One vertex of a face, line or point element: 0-based indices, -1 where absent.
struct Corner
{
  std::int32_t position;
  std::int32_t texcoord;
  std::int32_t normal;
};

enum class ElementKind : std::uint8_t
{
  Face,
  Line,
  Point
};

/// From `firstElement` on, until the next run, elements have this material,
/// smoothing group (0: flat) and part.
struct Run
{
  std::uint32_t firstElement;
  std::int32_t material;
  std::int32_t smoothing;
  std::int32_t part;
};

/// A distinct (o, g) pair of names, in the order the file first uses it.
struct Part
{
  std::string object;
  std::string group;
};

struct Mtllib
{
  std::string name; // as written after `mtllib`
  long line;
};

struct ObjData
{
  std::vector<float> positions;      // x y z
  std::vector<float> colours;        // r g b per position; empty when the file has none
  std::vector<float> texcoords;      // u v
  std::vector<float> normals;        // x y z
  std::vector<std::uint8_t> badPositions; // 1 where `v` was unusable; empty when none was
  std::vector<Corner> corners;
  std::vector<std::uint32_t> elementEnd; // element i's corners end here
  std::vector<ElementKind> elementKind;
  std::vector<Run> runs;
  std::vector<std::string> materialNames; // as used by `usemtl`; 0 is "" (none given)
  std::vector<long> materialLines;        // where each name was first used
  std::vector<Part> parts;
  std::vector<Mtllib> mtllibs;
  std::size_t skippedElements = 0;

  std::uint32_t elementBegin(std::size_t i) const { return i == 0 ? 0 : this->elementEnd[i - 1]; }
  std::size_t numberOfPositions() const { return this->positions.size() / 3; }
};

/// Parses OBJ text; problems go to `diagnostics` (an error when the text cannot be OBJ).
/// `parsed`, when given, is called now and then with where the parse has got to.
ObjData parseObj(std::string_view text, Diagnostics& diagnostics,
  const std::function<void(const char*)>& parsed = nullptr);
}

#endif
