// The OBJ text read into flat arrays, as the file numbers things: indices are resolved
// (negative ones included) and checked, but nothing is merged or triangulated yet.
#ifndef LabObjData_h
#define LabObjData_h

#include "LabBuffer.h"
#include "LabObjPart.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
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
  std::uint32_t smoothing;
  std::int32_t part;
};

/// Appends `run` (its firstElement not below the last's) so that runs stay the same
/// however the text was cut: none empty but the last, none with its predecessor's state.
inline void addRun(std::vector<Run>& runs, const Run& run)
{
  const auto sameState = [](const Run& a, const Run& b)
  { return a.material == b.material && a.smoothing == b.smoothing && a.part == b.part; };
  if (!runs.empty() && runs.back().firstElement == run.firstElement)
  {
    runs.back() = run; // nothing used the previous state
    if (runs.size() > 1 && sameState(runs[runs.size() - 2], run))
    {
      runs.pop_back();
    }
  }
  else if (runs.empty() || !sameState(runs.back(), run))
  {
    runs.push_back(run);
  }
}

struct Mtllib
{
  std::string name; // as written after `mtllib`
  long line;
};

struct ObjData
{
  Buffer<float> positions;                // x y z
  std::vector<float> colours;             // r g b per position; empty when the file has none
  Buffer<float> texcoords;                // u v
  Buffer<float> normals;                  // x y z
  std::vector<std::uint8_t> badPositions; // 1 where `v` was unusable; empty when none was
  Buffer<Corner> corners;
  Buffer<std::uint32_t> elementEnd; // element i's corners end here
  Buffer<ElementKind> elementKind;
  std::vector<Run> runs;
  std::vector<std::string> materialNames; // as used by `usemtl`; 0 is "" (none given)
  std::vector<long> materialLines;        // where each name was first used
  std::vector<Part> parts;
  std::vector<Mtllib> mtllibs;
  std::size_t skippedElements = 0;

  std::uint32_t elementBegin(std::size_t i) const { return i == 0 ? 0 : this->elementEnd[i - 1]; }
  std::size_t numberOfPositions() const { return this->positions.size() / 3; }
};

/// Called with a stretch of text [begin, end) that the parse has finished reading.
using TextDone = std::function<void(const char* begin, const char* end)>;

/// Copies `bytes` of the text at `at` into `into`; returns how many it copied (fewer: it failed).
using TextReader = std::function<size_t(const char* at, size_t bytes, char* into)>;
}

#endif
