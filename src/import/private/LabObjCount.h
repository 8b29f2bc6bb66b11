// The first pass over a piece of OBJ text: how many of each it holds, so that every
// array is allocated once, at its size (growing them was a third of the import time),
// and the state its last lines leave for the next piece.
#ifndef LabObjCount_h
#define LabObjCount_h

#include "LabObjData.h"
#include "LabObjLines.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace lablight::obj
{
struct Counts
{
  size_t positions = 0; // exact: every `v`, `vt`, `vn` line keeps its slot
  size_t texcoords = 0;
  size_t normals = 0;
  size_t elements = 0; // at most: skipped elements take none
  size_t corners = 0;
  long lines = 0;

  Counts& operator+=(const Counts& other);
};

/// The last `usemtl`, `o`, `g` and `s` arguments of the text before a piece.
struct CutState
{
  std::optional<std::string_view> material;
  std::optional<std::string_view> object;
  std::optional<std::string_view> group;
  std::optional<std::string_view> smoothing;

  /// `later`'s values where it has them.
  void update(const CutState& later);
};

struct PieceCount
{
  Counts counts;
  CutState state;
  long nulLine = 0; // the piece's line (1-based) with a NUL byte; 0 when none
};

/// Counts a piece of the text; with `read`, from copies of it, `window` bytes at a time
/// (a line longer than that, or what a read failed to copy, from the text itself).
PieceCount count(std::string_view piece, const TextDone& done, const TextReader& read = {}, size_t window = copyWindow);

/// Why a file with these counts cannot be imported (the arrays index with 32 bits, and
/// a face's n corners become up to 3n point ids), or empty when it can.
std::string beyondLimits(const Counts& total);
}

#endif
