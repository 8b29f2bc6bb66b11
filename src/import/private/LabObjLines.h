// The one walk over the lines of a piece of OBJ text, shared by its count and its parse,
// over the text itself or over copies of it.
#ifndef LabObjLines_h
#define LabObjLines_h

#include "LabHugePages.h"
#include "LabObjData.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string.h> // memrchr
#include <string_view>

namespace lablight::obj
{
/// Bytes of text between calls to a TextDone.
constexpr std::ptrdiff_t releaseEvery = 8 << 20;

/// Bytes of text copied at a time by a TextReader.
constexpr size_t copyWindow = 8 << 20;

/// Calls `visit(begin, end, number)` for each line (without its '\n'), numbered from
/// `firstNumber` on, until it returns false; `done` hears of the text read so far.
template <typename Visit>
void forEachLine(std::string_view text, long firstNumber, const TextDone& done, Visit&& visit)
{
  const char* at = text.data();
  const char* released = at;
  const char* end = at + text.size();
  for (long number = firstNumber; at < end; ++number)
  {
    const char* lineEnd = static_cast<const char*>(std::memchr(at, '\n', static_cast<size_t>(end - at)));
    lineEnd = lineEnd ? lineEnd : end;
    if (!visit(at, lineEnd, number))
    {
      return;
    }
    at = lineEnd + 1;
    if (done && at - released > releaseEvery)
    {
      done(released, at);
      released = at;
    }
  }
}

/// Calls `visit(text, toPiece)` on stretches of whole lines of `piece`, in order, until it
/// returns false: copies read with `read`, `window` bytes at a time into one buffer (in huge
/// pages), whose bytes lie `toPiece` bytes further in the piece. A line longer than the
/// window, or what a read failed to copy, is visited where it lies (`toPiece` 0).
/// Why copies: the mapped text's fresh 4 KiB pages cost three times as much as the copy
/// (a line walk over a 104 MB file: 150-228 ms mapped, 50-66 ms read so).
template <typename Visit>
void forEachCopy(std::string_view piece, const TextReader& read, size_t window, Visit&& visit)
{
  const ScratchBuffer copy(std::min(window, piece.size()));
  const char* at = piece.data();
  const char* end = at + piece.size();
  while (at < end)
  {
    const size_t wanted = std::min(copy.size(), static_cast<size_t>(end - at));
    const size_t got = read(at, wanted, copy.data());
    const char* lastLineEnd = static_cast<const char*>(memrchr(copy.data(), '\n', got));
    // Whole lines only; the text's end ends the last one.
    size_t whole = at + got == end ? got : lastLineEnd ? static_cast<size_t>(lastLineEnd - copy.data()) + 1 : 0;
    std::string_view text(copy.data(), whole);
    std::ptrdiff_t toPiece = at - copy.data();
    if (got < wanted && at + got != end)
    {
      whole = 0; // a failed read: the rest is visited in the text itself
    }
    if (whole == 0)
    {
      const char* lineEnd = static_cast<const char*>(std::memchr(at, '\n', static_cast<size_t>(end - at)));
      whole = lineEnd ? static_cast<size_t>(lineEnd - at) + 1 : static_cast<size_t>(end - at);
      text = std::string_view(at, whole);
      toPiece = 0;
    }
    if (!visit(text, toPiece))
    {
      return;
    }
    at += whole;
  }
}
}

#endif
