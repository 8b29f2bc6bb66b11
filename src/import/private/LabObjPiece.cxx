#include "LabObjPiece.h"

#include "LabObjLineReader.h"
#include "LabObjLines.h"
#include "LabObjNumbering.h"

#include <cmath>
#include <cstring>

namespace lablight::obj
{
namespace
{
/// The smoothing group `s` gives (0: off); `valid` false, and 0, when the word is
/// neither "off" nor a whole number from 0 to 4294967295 (as exporters write them).
std::uint32_t smoothingGroup(std::string_view word, bool& valid)
{
  std::uint32_t value = 0;
  const char* last = word.data() + word.size();
  const auto [end, status] = std::from_chars(word.data(), last, value);
  valid = word == "off" || (status == std::errc() && end == last);
  return valid ? value : 0;
}

class Parser
{
public:
  Parser(const PieceStart& start, ObjData& shared, Piece& piece)
    : Start(start)
    , Shared(shared)
    , Data(piece.local)
    , Report(piece.report)
    , Materials(withNone(piece.local.materialNames))
    , Parts(withNone(piece.local.parts))
  {
    this->Data.materialLines.assign(1, 0);
    // The state at the cut, as the earlier pieces' last lines left it.
    const CutState& state = start.state;
    this->Object = std::string(state.object.value_or(""));
    this->Group = std::string(state.group.value_or(""));
    bool valid = true;
    this->State = { 0, this->material(std::string(state.material.value_or(""))),
      smoothingGroup(state.smoothing.value_or(""), valid), this->part() };
    this->Data.runs.push_back(this->State);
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
      this->numbers(
        in, this->Shared.texcoords.data() + 2 * (this->Start.before.texcoords + this->Texcoords++), 1, 2, "vt");
    }
    else if (keyword == "vn")
    {
      this->numbers(in, this->Shared.normals.data() + 3 * (this->Start.before.normals + this->Normals++), 3, 3, "vn");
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
      bool valid = true;
      this->State.smoothing = smoothingGroup(group, valid);
      if (!valid)
      {
        this->Report.warning(this->LineNumber,
          "expected a smoothing group number (0 to 4294967295) or 'off', got '" + std::string(group) + "'; flat");
      }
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
    const size_t index = this->Positions++; // of the piece's own
    float* position = this->Shared.positions.data() + 3 * (this->Start.before.positions + index);
    for (int i = 0; i < 3; ++i)
    {
      position[i] = usable ? value[i] : 0.0f;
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

  void numbers(LineReader& in, float* into, int least, int kept, const char* what)
  {
    float value[3] = { 0, 0, 0 };
    int count = 0;
    std::string_view bad;
    while (!in.atEnd())
    {
      float extra = 0;
      if (!in.number(count < 3 ? value[count] : extra, bad))
      {
        this->Report.warning(
          this->LineNumber, std::string(what) + ": expected a number, got '" + std::string(bad) + "'");
        break;
      }
      ++count;
    }
    if (bad.empty() && count < least)
    {
      this->Report.warning(this->LineNumber,
        std::string(what) + " needs " + std::to_string(least) + " numbers, got " + std::to_string(count));
    }
    // Kept even when unusable, so that the indices of the later ones stay right.
    std::memcpy(into, value, sizeof(float) * kept);
  }

  /// A raw OBJ index into `count` items, or -1 with a warning when it is out of range.
  std::int32_t resolve(long raw, size_t count, const char* what, std::string_view text)
  {
    const long index = raw < 0 ? static_cast<long>(count) + raw : raw - 1;
    if (index < 0 || index >= static_cast<long>(count))
    {
      const bool huge = raw == LineReader::tooLarge || raw == -LineReader::tooLarge;
      this->Report.warning(this->LineNumber,
        "'" + std::string(text) + "': " + what + " index " + (huge ? "of more than 18 digits" : std::to_string(raw)) +
          " is out of range (" + std::to_string(count) + " so far); element skipped");
      return -1;
    }
    return static_cast<std::int32_t>(index);
  }

  /// Whether vertex `position` (of the whole file) was unusable.
  bool badPosition(std::int32_t position) const
  {
    const size_t earlier = this->Start.before.positions;
    const std::vector<std::uint8_t>& bad =
      size_t(position) < earlier ? *this->Start.earlierBad : this->Data.badPositions;
    const size_t index = size_t(position) < earlier ? size_t(position) : size_t(position) - earlier;
    return index < bad.size() && bad[index];
  }

  void element(LineReader& in, ElementKind kind, size_t least)
  {
    Corner* corners = this->Shared.corners.data() + this->Start.before.corners; // none at all for a bare `f`
    const size_t first = this->Corners;
    size_t written = first;
    const size_t positions = this->Start.before.positions + this->Positions;
    const size_t texcoords = this->Start.before.texcoords + this->Texcoords;
    const size_t normals = this->Start.before.normals + this->Normals;
    bool usable = true;
    while (usable && !in.atEnd())
    {
      long v = 0;
      long vt = LineReader::absent;
      long vn = LineReader::absent;
      std::string_view text;
      if (!in.corner(v, vt, vn, text))
      {
        this->Report.warning(
          this->LineNumber, "expected v, v/vt, v//vn or v/vt/vn, got '" + std::string(text) + "'; element skipped");
        usable = false;
        break;
      }
      Corner corner{ this->resolve(v, positions, "vertex", text), -1, -1 };
      if (vt != LineReader::absent)
      {
        corner.texcoord = this->resolve(vt, texcoords, "texture coordinate", text);
        usable = usable && corner.texcoord >= 0;
      }
      if (vn != LineReader::absent)
      {
        corner.normal = this->resolve(vn, normals, "normal", text);
        usable = usable && corner.normal >= 0;
      }
      usable = usable && corner.position >= 0;
      if (usable && this->badPosition(corner.position))
      {
        this->Report.warning(this->LineNumber, "'" + std::string(text) + "' is an unusable vertex; element skipped");
        usable = false;
      }
      corners[written++] = corner;
    }
    if (usable && written - first < least)
    {
      this->Report.warning(this->LineNumber,
        "needs at least " + std::to_string(least) + " vertices, got " + std::to_string(written - first) +
          "; element skipped");
      usable = false;
    }
    if (!usable)
    {
      ++this->Data.skippedElements;
      return;
    }
    this->Corners = written;
    const size_t element = this->Start.before.elements + this->Elements++;
    this->Shared.elementEnd[element] = static_cast<std::uint32_t>(this->Start.before.corners + written);
    this->Shared.elementKind[element] = kind;
  }

  /// The names a piece starts with: number 0 for "no material" and "no part" given.
  template <typename Name>
  static std::vector<Name>& withNone(std::vector<Name>& names)
  {
    names.assign(1, Name{});
    return names;
  }

  std::int32_t material(const std::string& name)
  {
    bool added = false;
    const std::int32_t number = this->Materials.number(name, added);
    if (added)
    {
      this->Data.materialLines.push_back(this->LineNumber);
    }
    return number;
  }

  std::int32_t part()
  {
    bool added = false;
    return this->Parts.number({ this->Object, this->Group }, added);
  }

  void stateChanged()
  {
    this->State.firstElement = static_cast<std::uint32_t>(this->Elements);
    addRun(this->Data.runs, this->State);
  }

public:
  size_t elements() const { return this->Elements; }
  size_t corners() const { return this->Corners; }

private:
  const PieceStart& Start;
  ObjData& Shared;
  ObjData& Data;
  Diagnostics& Report;
  size_t Elements = 0;
  size_t Corners = 0;
  size_t Positions = 0;
  size_t Texcoords = 0;
  size_t Normals = 0;
  Run State{ 0, 0, 0, 0 };
  Numbering<std::string> Materials;
  Numbering<Part, PartOrder> Parts;
  std::string Object;
  std::string Group;
  long LineNumber = 0;
};
}

void parsePiece(std::string_view text, const PieceStart& start, ObjData& shared, Piece& piece, const TextDone& done,
  const TextReader& read, size_t window)
{
  Parser parser(start, shared, piece);
  long next = start.before.lines + 1;
  const auto parseLines = [&](std::string_view lines, const TextDone& linesDone)
  {
    forEachLine(lines, next, linesDone,
      [&](const char* at, const char* lineEnd, long number)
      {
        LineReader in(at, lineEnd);
        parser.line(in, number);
        next = number + 1;
        return true;
      });
  };
  if (!read)
  {
    parseLines(text, done);
  }
  else
  {
    forEachCopy(text, read, window,
      [&](std::string_view lines, std::ptrdiff_t toPiece)
      {
        parseLines(lines, toPiece == 0 ? done : nullptr); // the text itself: its pages can go
        return true;
      });
  }
  piece.elements = parser.elements();
  piece.corners = parser.corners();
}
}
