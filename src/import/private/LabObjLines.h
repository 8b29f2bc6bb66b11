// The one walk over the lines of a piece of OBJ text, shared by its count and its parse.
#ifndef LabObjLines_h
#define LabObjLines_h

#include "LabObjData.h"

#include <cstddef>
#include <cstring>
#include <string_view>

namespace lablight::obj
{
/// Bytes of text between calls to a TextDone.
constexpr std::ptrdiff_t releaseEvery = 8 << 20;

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
}

#endif
