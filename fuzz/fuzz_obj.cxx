// libFuzzer target: the OBJ parser, lablight::obj::parseObj, on the fuzzed bytes as OBJ
// text, with the invariants its callers rely on checked on what it returns.
#include "LabObjCount.h"
#include "LabObjParse.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
using lablight::obj::Diagnostics;
using lablight::obj::ObjData;

// The parser's entry, cut into 1 to 4 pieces by the input's size so that the merge of
// pieces is fuzzed too (and no threads start for one piece).
ObjData parse(std::string_view text, Diagnostics& diagnostics)
{
  lablight::obj::ParseOptions options;
  options.pieces = 1 + text.size() % 4;
  return lablight::obj::parseObj(text, diagnostics, options);
}

void require(bool holds, const char* what)
{
  if (!holds)
  {
    std::fprintf(stderr, "fuzz_obj: invariant broken: %s\n", what);
    std::abort();
  }
}

// What LabObjMesh indexes without checking: every index in range, runs and elements in order.
void check(const ObjData& obj)
{
  const std::size_t positions = obj.numberOfPositions();
  const std::size_t texcoords = obj.texcoords.size() / 2;
  const std::size_t normals = obj.normals.size() / 3;
  require(obj.positions.size() % 3 == 0 && obj.texcoords.size() % 2 == 0 && obj.normals.size() % 3 == 0,
    "array sizes are whole tuples");
  require(obj.colours.empty() || obj.colours.size() == obj.positions.size(), "one colour per position");
  require(obj.badPositions.size() <= positions, "bad flags (sized up to the last bad one) within the positions");
  for (std::size_t i = 0; i < obj.corners.size(); ++i)
  {
    const auto& corner = obj.corners[i];
    require(corner.position >= 0 && static_cast<std::size_t>(corner.position) < positions, "corner position");
    require(corner.texcoord >= -1 && (corner.texcoord < 0 || static_cast<std::size_t>(corner.texcoord) < texcoords),
      "corner texcoord");
    require(
      corner.normal >= -1 && (corner.normal < 0 || static_cast<std::size_t>(corner.normal) < normals), "corner normal");
  }
  require(obj.elementEnd.size() == obj.elementKind.size(), "one kind per element");
  for (std::size_t i = 0; i < obj.elementEnd.size(); ++i)
  {
    require(obj.elementBegin(i) <= obj.elementEnd[i], "elements in order");
  }
  require(obj.elementEnd.size() == 0 || obj.elementEnd[obj.elementEnd.size() - 1] == obj.corners.size(),
    "the last element ends with the corners");
  for (std::size_t i = 0; i < obj.runs.size(); ++i)
  {
    const auto& run = obj.runs[i];
    require(run.firstElement <= obj.elementEnd.size(), "run inside the elements");
    require(i == 0 || obj.runs[i - 1].firstElement <= run.firstElement, "runs in order");
    require(run.material >= 0 && static_cast<std::size_t>(run.material) < obj.materialNames.size(), "run material");
    require(run.part >= -1 && (run.part < 0 || static_cast<std::size_t>(run.part) < obj.parts.size()), "run part");
  }
  require(obj.materialLines.size() == obj.materialNames.size(), "one line per material name");
}

// A reader as of a mapped file, and its window by the input's size.
std::size_t copyText(const char* at, std::size_t bytes, char* into)
{
  std::memcpy(into, at, bytes);
  return bytes;
}

std::size_t windowFor(std::string_view text)
{
  return 1 + text.size() % 61;
}

// The count through copies a window at a time (as of a mapped file) counts what the text does.
void checkWindowedCount(std::string_view text)
{
  const auto direct = lablight::obj::count(text, nullptr);
  const auto windowed = lablight::obj::count(text, nullptr, copyText, windowFor(text));
  const auto& a = direct.counts;
  const auto& b = windowed.counts;
  require(a.positions == b.positions && a.texcoords == b.texcoords && a.normals == b.normals &&
      a.elements == b.elements && a.corners == b.corners && a.lines == b.lines && direct.nulLine == windowed.nulLine,
    "the windowed count is the text's count");
  require(direct.state.material == windowed.state.material && direct.state.object == windowed.state.object &&
      direct.state.group == windowed.state.group && direct.state.smoothing == windowed.state.smoothing,
    "the windowed count's state is the text's");
}

template <typename Array>
bool sameBytes(const Array& a, const Array& b)
{
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof a[0]) == 0);
}

// The parse through copies a window at a time parses what the text does.
void checkWindowedParse(std::string_view text, const ObjData& direct, const Diagnostics& directReport)
{
  Diagnostics report;
  report.setFile("fuzz.obj");
  lablight::obj::ParseOptions options;
  options.pieces = 1 + text.size() % 4;
  options.read = copyText;
  options.window = windowFor(text);
  const ObjData windowed = lablight::obj::parseObj(text, report, options);
  require(report.errorLine() == directReport.errorLine() && report.warnings() == directReport.warnings() &&
      report.details() == directReport.details(),
    "the windowed parse reports what the text's does");
  require(sameBytes(windowed.positions, direct.positions) && sameBytes(windowed.colours, direct.colours) &&
      sameBytes(windowed.texcoords, direct.texcoords) && sameBytes(windowed.normals, direct.normals) &&
      sameBytes(windowed.badPositions, direct.badPositions) && sameBytes(windowed.corners, direct.corners) &&
      sameBytes(windowed.elementEnd, direct.elementEnd) && sameBytes(windowed.elementKind, direct.elementKind) &&
      sameBytes(windowed.runs, direct.runs) && windowed.materialNames == direct.materialNames &&
      windowed.materialLines == direct.materialLines && windowed.parts.size() == direct.parts.size() &&
      windowed.mtllibs.size() == direct.mtllibs.size() && windowed.skippedElements == direct.skippedElements,
    "the windowed parse's data is the text's");
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Diagnostics diagnostics;
  diagnostics.setFile("fuzz.obj");
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  checkWindowedCount(text);
  const ObjData obj = parse(text, diagnostics);
  checkWindowedParse(text, obj, diagnostics);
  if (!diagnostics.failed())
  {
    check(obj);
  }
  return 0;
}
