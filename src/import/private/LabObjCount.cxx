#include "LabObjCount.h"

#include "LabObjLineReader.h"
#include "LabObjLines.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

namespace lablight::obj
{
namespace
{
/// Bytes searched for a NUL at a time: small enough to stay in the cache for the count.
constexpr std::ptrdiff_t nulStretch = 64 << 10;

/// isBlank in byte-wide comparisons, which the compiler vectorises, unlike isBlank's 64-bit
/// shift (kept for the parser's loops, which perf found slower with these comparisons).
constexpr bool isBlankByte(char c)
{
  const auto byte = static_cast<unsigned char>(c);
  return (byte == ' ') | ((static_cast<unsigned char>(byte - '\t') <= '\r' - '\t') & (byte != '\n'));
}

constexpr bool sameAsIsBlank()
{
  for (int c = 0; c < 256; ++c)
  {
    if (isBlankByte(static_cast<char>(c)) != isBlank(static_cast<char>(c)))
    {
      return false;
    }
  }
  return true;
}
static_assert(sameAsIsBlank(), "isBlankByte is isBlank");

/// How many words LineReader reads in `text`, with no branch per character (word ends
/// were mispredicted: two thirds of the count's samples in perf annotate), each word's
/// start found from two characters rather than from the state the one before left: a
/// loop the compiler vectorises (f lines' words 2.5 times as fast).
size_t wordsIn(std::string_view text)
{
  if (text.empty())
  {
    return 0;
  }
  const char* c = text.data();
  size_t words = !isBlankByte(c[0]);
  for (size_t i = 1; i < text.size(); ++i)
  {
    const bool afterBlank = isBlankByte(c[i - 1]);
    const bool blank = isBlankByte(c[i]);
    words += afterBlank & !blank;
  }
  return words;
}
}

Counts& Counts::operator+=(const Counts& other)
{
  this->positions += other.positions;
  this->texcoords += other.texcoords;
  this->normals += other.normals;
  this->elements += other.elements;
  this->corners += other.corners;
  this->lines += other.lines;
  return *this;
}

void CutState::update(const CutState& later)
{
  this->material = later.material ? later.material : this->material;
  this->object = later.object ? later.object : this->object;
  this->group = later.group ? later.group : this->group;
  this->smoothing = later.smoothing ? later.smoothing : this->smoothing;
}

std::string beyondLimits(const Counts& total)
{
  constexpr size_t most = std::numeric_limits<std::int32_t>::max();
  const std::pair<size_t, const char*> counts[] = { { total.positions, "vertices" },
    { total.texcoords, "texture coordinates" }, { total.normals, "normals" }, { total.elements, "elements" } };
  for (const auto& [number, what] : counts)
  {
    if (number > most)
    {
      return std::to_string(number) + " " + what + " are more than one import holds (" + std::to_string(most) + ")";
    }
  }
  if (total.corners > most / 3)
  {
    return std::to_string(total.corners) + " element corners are more than one import holds (" +
      std::to_string(most / 3) + ")";
  }
  return {};
}

namespace
{
/// Counts the lines of `text` (numbered from `firstNumber`) into `result`, up to a NUL
/// byte; the state's names point `toPiece` bytes further (into the piece, when `text` is
/// a copy of it).
void countLines(
  std::string_view text, std::ptrdiff_t toPiece, long firstNumber, const TextDone& done, PieceCount& result)
{
  Counts& counts = result.counts;
  const char* textEnd = text.data() + text.size();
  const char* clean = text.data(); // no NUL before it, unless at `nul`
  const char* nul = nullptr;
  const auto inPiece = [toPiece](std::string_view name)
  { return std::string_view(name.data() + toPiece, name.size()); };
  forEachLine(text, firstNumber, done,
    [&](const char* at, const char* lineEnd, long number)
    {
      counts.lines = number;
      if (!nul && lineEnd > clean)
      {
        // One search a stretch, not one a line: the per-line search cost as much as the count.
        clean = std::min(textEnd, std::max(lineEnd, at + nulStretch));
        nul = static_cast<const char*>(std::memchr(at, '\0', static_cast<size_t>(clean - at)));
      }
      if (nul && nul < lineEnd)
      {
        result.nulLine = number;
        return false;
      }
      // The keyword read as the parser reads it, so that the counts match its own.
      LineReader in(at, lineEnd);
      const std::string_view keyword = in.word();
      if (keyword == "v")
      {
        ++counts.positions;
      }
      else if (keyword == "vt")
      {
        ++counts.texcoords;
      }
      else if (keyword == "vn")
      {
        ++counts.normals;
      }
      else if (keyword == "f" || keyword == "l" || keyword == "p")
      {
        ++counts.elements;
        counts.corners += wordsIn(in.rest());
      }
      else if (keyword == "usemtl")
      {
        result.state.material = inPiece(in.rest());
      }
      else if (keyword == "o")
      {
        result.state.object = inPiece(in.rest());
      }
      else if (keyword == "g")
      {
        result.state.group = inPiece(in.rest());
      }
      else if (keyword == "s")
      {
        result.state.smoothing = inPiece(in.word());
      }
      return true;
    });
}
}

PieceCount count(std::string_view piece, const TextDone& done, const TextReader& read, size_t window)
{
  PieceCount result;
  if (!read)
  {
    countLines(piece, 0, 1, done, result);
    return result;
  }
  forEachCopy(piece, read, window,
    [&](std::string_view text, std::ptrdiff_t toPiece)
    {
      countLines(text, toPiece, result.counts.lines + 1, nullptr, result);
      return result.nulLine == 0;
    });
  return result;
}
}
