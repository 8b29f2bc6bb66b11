#include "LabObjParse.h"

#include <charconv>
#include <cstring>
#include <cmath>
#include <limits>
#include <map>

namespace lablight::obj
{
namespace
{
constexpr std::ptrdiff_t releaseEvery = 8 << 20; // bytes of text between calls to `parsed`

bool isBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string_view trimmed(std::string_view text)
{
  while (!text.empty() && isBlank(text.front()))
  {
    text.remove_prefix(1);
  }
  while (!text.empty() && isBlank(text.back()))
  {
    text.remove_suffix(1);
  }
  return text;
}

/// Reads the words of one line; numbers are parsed in place, without copies.
class LineReader
{
public:
  static constexpr long absent = std::numeric_limits<long>::min();

  LineReader(const char* begin, const char* end)
    : At(begin)
    , End(end)
  {
  }

  bool atEnd()
  {
    this->skipBlanks();
    return this->At == this->End;
  }

  std::string_view word()
  {
    this->skipBlanks();
    const char* start = this->At;
    while (this->At != this->End && !isBlank(*this->At))
    {
      ++this->At;
    }
    return { start, static_cast<size_t>(this->At - start) };
  }

  std::string_view rest() { return trimmed({ this->At, static_cast<size_t>(this->End - this->At) }); }

  /// A whole word that is a number; false (and the word kept in `bad`) otherwise.
  bool number(float& value, std::string_view& bad)
  {
    const std::string_view text = this->word();
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+' && last - first > 1 && first[1] != '-')
    {
      ++first; // from_chars takes no '+'
    }
    const auto [end, status] = std::from_chars(first, last, value);
    if (status != std::errc() || end != last || text.empty())
    {
      bad = text;
      return false;
    }
    return true;
  }

  /// One corner `v`, `v/vt`, `v//vn` or `v/vt/vn`; raw 1-based or negative indices,
  /// `absent` where not given. False when the word is not of that form.
  bool corner(long& v, long& vt, long& vn, std::string_view& text)
  {
    text = this->word();
    const char* p = text.data();
    const char* last = p + text.size();
    vt = vn = absent;
    if (!integer(p, last, v))
    {
      return false;
    }
    if (p != last && *p == '/')
    {
      ++p;
      if (p != last && *p != '/' && !integer(p, last, vt))
      {
        return false;
      }
      if (p != last && *p == '/')
      {
        ++p;
        if (!integer(p, last, vn))
        {
          return false;
        }
      }
    }
    return p == last;
  }

private:
  /// A decimal integer with an optional sign (hand-written: from_chars was a tenth of
  /// the import).
  static bool integer(const char*& p, const char* last, long& value)
  {
    const bool negative = p != last && *p == '-';
    const char* digit = p + (negative || (p != last && *p == '+'));
    long magnitude = 0;
    const char* first = digit;
    for (; digit != last && *digit >= '0' && *digit <= '9' && digit - first < 18; ++digit)
    {
      magnitude = magnitude * 10 + (*digit - '0');
    }
    if (digit == first || (digit != last && *digit >= '0' && *digit <= '9'))
    {
      return false; // no digits, or too many
    }
    value = negative ? -magnitude : magnitude;
    p = digit;
    return true;
  }

  void skipBlanks()
  {
    while (this->At != this->End && isBlank(*this->At))
    {
      ++this->At;
    }
  }

  const char* At;
  const char* End;
};

/// How many of each the text holds, counted before parsing so that every array is
/// allocated once, at its size (growing them was a third of the import time).
struct Counts
{
  size_t positions = 0;
  size_t texcoords = 0;
  size_t normals = 0;
  size_t elements = 0;
  size_t corners = 0;
};

Counts count(std::string_view text, const std::function<void(const char*)>& parsed)
{
  Counts counts;
  const char* at = text.data();
  const char* end = at + text.size();
  const char* released = at;
  while (at < end)
  {
    const char* lineEnd = static_cast<const char*>(std::memchr(at, '\n', static_cast<size_t>(end - at)));
    lineEnd = lineEnd ? lineEnd : end;
    if (lineEnd - at >= 2 && isBlank(at[1]))
    {
      if (at[0] == 'v')
      {
        ++counts.positions;
      }
      else if (at[0] == 'f' || at[0] == 'l' || at[0] == 'p')
      {
        ++counts.elements;
        for (const char* c = at + 1; c + 1 < lineEnd; ++c)
        {
          counts.corners += isBlank(*c) && !isBlank(c[1]);
        }
      }
    }
    else if (lineEnd - at >= 3 && at[0] == 'v' && isBlank(at[2]))
    {
      counts.texcoords += at[1] == 't';
      counts.normals += at[1] == 'n';
    }
    at = lineEnd + 1;
    if (parsed && at - released > releaseEvery)
    {
      parsed(at);
      released = at;
    }
  }
  return counts;
}

class Parser
{
public:
  Parser(Diagnostics& diagnostics, const Counts& counts)
    : Report(diagnostics)
  {
    this->Data.positions.reserve(3 * counts.positions);
    this->Data.texcoords.reserve(2 * counts.texcoords);
    this->Data.normals.reserve(3 * counts.normals);
    this->Data.corners.reserve(counts.corners);
    this->Data.elementEnd.reserve(counts.elements);
    this->Data.elementKind.reserve(counts.elements);
    this->Data.materialNames.push_back("");
    this->Data.materialLines.push_back(0);
    this->Data.parts.push_back({});
    this->Data.runs.push_back({ 0, 0, 0, 0 });
  }

  void line(LineReader& in, long lineNumber)
  {
    this->LineNumber = lineNumber;
    const std::string_view keyword = in.word();
    if (keyword.empty() || keyword.front() == '#')
    {
      return;
    }
    if (keyword == "v")
    {
      this->vertex(in);
    }
    else if (keyword == "vt")
    {
      this->numbers(in, this->Data.texcoords, 1, 2, "vt");
    }
    else if (keyword == "vn")
    {
      this->numbers(in, this->Data.normals, 3, 3, "vn");
    }
    else if (keyword == "f")
    {
      this->element(in, ElementKind::Face, 3);
    }
    else if (keyword == "l")
    {
      this->element(in, ElementKind::Line, 2);
    }
    else if (keyword == "p")
    {
      this->element(in, ElementKind::Point, 1);
    }
    else if (keyword == "usemtl")
    {
      this->State.material = this->material(std::string(in.rest()));
      this->stateChanged();
    }
    else if (keyword == "o" || keyword == "g")
    {
      (keyword == "o" ? this->Object : this->Group) = std::string(in.rest());
      this->State.part = this->part();
      this->stateChanged();
    }
    else if (keyword == "s")
    {
      const std::string_view group = in.word();
      long value = 0;
      const auto [end, status] = std::from_chars(group.data(), group.data() + group.size(), value);
      if (group != "off" && (status != std::errc() || end != group.data() + group.size()))
      {
        this->Report.warning(this->LineNumber, "expected a smoothing group number or 'off', got '" + std::string(group) + "'");
      }
      this->State.smoothing = static_cast<std::int32_t>(value);
      this->stateChanged();
    }
    else if (keyword == "mtllib")
    {
      this->Data.mtllibs.push_back({ std::string(in.rest()), this->LineNumber });
    }
    else
    {
      this->Report.detail(this->LineNumber, "'" + std::string(keyword) + "' skipped");
    }
  }

  ObjData finish() { return std::move(this->Data); }

private:
  void vertex(LineReader& in)
  {
    float value[7];
    int count = 0;
    std::string_view bad;
    bool usable = true;
    while (count < 7 && !in.atEnd())
    {
      if (!in.number(value[count], bad))
      {
        this->Report.warning(this->LineNumber, "expected a number, got '" + std::string(bad) + "'");
        usable = false;
        break;
      }
      usable = usable && std::isfinite(value[count]);
      ++count;
    }
    if (usable && count < 3)
    {
      this->Report.warning(this->LineNumber, "a vertex needs 3 coordinates, got " + std::to_string(count));
      usable = false;
    }
    else if (count >= 3 && !usable && bad.empty())
    {
      this->Report.warning(this->LineNumber, "coordinate is not a finite number");
    }
    std::vector<float>& positions = this->Data.positions;
    const size_t index = positions.size() / 3;
    for (int i = 0; i < 3; ++i)
    {
      positions.push_back(usable ? value[i] : 0.0f);
    }
    if (!usable)
    {
      this->Data.badPositions.resize(index + 1, 0);
      this->Data.badPositions[index] = 1;
    }
    if (count == 6 && usable)
    {
      std::vector<float>& colours = this->Data.colours;
      colours.resize(index * 3, 1.0f); // white for the vertices that came before
      colours.insert(colours.end(), value + 3, value + 6);
    }
    else if (!this->Data.colours.empty())
    {
      this->Data.colours.insert(this->Data.colours.end(), 3, 1.0f);
    }
  }

  void numbers(LineReader& in, std::vector<float>& into, int least, int kept, const char* what)
  {
    float value[3] = { 0, 0, 0 };
    int count = 0;
    std::string_view bad;
    while (!in.atEnd())
    {
      float extra = 0;
      if (!in.number(count < 3 ? value[count] : extra, bad))
      {
        this->Report.warning(this->LineNumber, std::string(what) + ": expected a number, got '" + std::string(bad) + "'");
        break;
      }
      ++count;
    }
    if (bad.empty() && count < least)
    {
      this->Report.warning(this->LineNumber, std::string(what) + " needs " + std::to_string(least) + " numbers, got " + std::to_string(count));
    }
    // Kept even when unusable, so that the indices of the later ones stay right.
    into.insert(into.end(), value, value + kept);
  }

  /// A raw OBJ index into `count` items, or -1 with a warning when it is out of range.
  std::int32_t resolve(long raw, size_t count, const char* what, std::string_view text)
  {
    const long index = raw < 0 ? static_cast<long>(count) + raw : raw - 1;
    if (index < 0 || index >= static_cast<long>(count))
    {
      this->Report.warning(this->LineNumber, "'" + std::string(text) + "': " + what + " index " + std::to_string(raw) +
          " is out of range (" + std::to_string(count) + " so far); element skipped");
      return -1;
    }
    return static_cast<std::int32_t>(index);
  }

  void element(LineReader& in, ElementKind kind, size_t least)
  {
    std::vector<Corner>& corners = this->Data.corners;
    const size_t first = corners.size();
    const size_t positions = this->Data.numberOfPositions();
    bool usable = true;
    while (usable && !in.atEnd())
    {
      long v = 0;
      long vt = LineReader::absent;
      long vn = LineReader::absent;
      std::string_view text;
      if (!in.corner(v, vt, vn, text))
      {
        this->Report.warning(this->LineNumber, "expected v, v/vt, v//vn or v/vt/vn, got '" + std::string(text) + "'; element skipped");
        usable = false;
        break;
      }
      Corner corner{ this->resolve(v, positions, "vertex", text), -1, -1 };
      if (vt != LineReader::absent)
      {
        corner.texcoord = this->resolve(vt, this->Data.texcoords.size() / 2, "texture coordinate", text);
        usable = usable && corner.texcoord >= 0;
      }
      if (vn != LineReader::absent)
      {
        corner.normal = this->resolve(vn, this->Data.normals.size() / 3, "normal", text);
        usable = usable && corner.normal >= 0;
      }
      usable = usable && corner.position >= 0;
      if (usable && !this->Data.badPositions.empty() && this->Data.badPositions.size() > size_t(corner.position) &&
        this->Data.badPositions[corner.position])
      {
        this->Report.warning(this->LineNumber, "'" + std::string(text) + "' is an unusable vertex; element skipped");
        usable = false;
      }
      corners.push_back(corner);
    }
    if (usable && corners.size() - first < least)
    {
      this->Report.warning(this->LineNumber, "needs at least " + std::to_string(least) + " vertices, got " +
          std::to_string(corners.size() - first) + "; element skipped");
      usable = false;
    }
    if (!usable)
    {
      corners.resize(first);
      ++this->Data.skippedElements;
      return;
    }
    this->Data.elementEnd.push_back(static_cast<std::uint32_t>(corners.size()));
    this->Data.elementKind.push_back(kind);
  }

  std::int32_t material(const std::string& name)
  {
    auto [at, added] = this->Materials.emplace(name, static_cast<std::int32_t>(this->Data.materialNames.size()));
    if (added)
    {
      this->Data.materialNames.push_back(name);
      this->Data.materialLines.push_back(this->LineNumber);
    }
    return at->second;
  }

  std::int32_t part()
  {
    auto [at, added] = this->Parts.emplace(std::make_pair(this->Object, this->Group),
      static_cast<std::int32_t>(this->Data.parts.size()));
    if (added)
    {
      this->Data.parts.push_back({ this->Object, this->Group });
    }
    return at->second;
  }

  void stateChanged()
  {
    Run& last = this->Data.runs.back();
    this->State.firstElement = static_cast<std::uint32_t>(this->Data.elementEnd.size());
    if (last.firstElement == this->State.firstElement)
    {
      last = this->State; // nothing used the previous state
    }
    else
    {
      this->Data.runs.push_back(this->State);
    }
  }

  Diagnostics& Report;
  ObjData Data;
  Run State{ 0, 0, 0, 0 };
  std::string Object;
  std::string Group;
  std::map<std::string, std::int32_t> Materials{ { "", 0 } };
  std::map<std::pair<std::string, std::string>, std::int32_t> Parts{ { {}, 0 } };
  long LineNumber = 0;
};

/// Text that is not 8-bit OBJ at all: UTF-16 or binary.
bool refuseEncoding(std::string_view text, Diagnostics& diagnostics)
{
  if (text.size() >= 2 && ((text[0] == '\xfe' && text[1] == '\xff') || (text[0] == '\xff' && text[1] == '\xfe')))
  {
    diagnostics.error(1, "UTF-16 text; OBJ must be ASCII or UTF-8");
    return true;
  }
  long line = 1;
  for (char c : text)
  {
    if (c == '\0')
    {
      diagnostics.error(line, "binary data (a NUL byte); not an OBJ text file");
      return true;
    }
    line += c == '\n';
  }
  return false;
}
}

ObjData parseObj(std::string_view text, Diagnostics& diagnostics, const std::function<void(const char*)>& parsed)
{
  if (text.empty())
  {
    diagnostics.error(0, "the file is empty");
    return {};
  }
  if (refuseEncoding(text, diagnostics))
  {
    return {};
  }
  if (text.substr(0, 3) == "\xef\xbb\xbf")
  {
    text.remove_prefix(3); // a UTF-8 byte order mark
  }
  Parser parser(diagnostics, count(text, parsed));
  const char* at = text.data();
  const char* released = at;
  const char* end = at + text.size();
  long lineNumber = 0;
  while (at < end)
  {
    const char* lineEnd = static_cast<const char*>(std::memchr(at, '\n', static_cast<size_t>(end - at)));
    lineEnd = lineEnd ? lineEnd : end;
    LineReader in(at, lineEnd);
    parser.line(in, ++lineNumber);
    at = lineEnd + 1;
    if (parsed && at - released > releaseEvery)
    {
      parsed(at);
      released = at;
    }
  }
  return parser.finish();
}
}
