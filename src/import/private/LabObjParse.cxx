#include "LabObjParse.h"

#include "LabObjPiece.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <thread>

namespace lablight::obj
{
namespace
{
/// Text that is not 8-bit OBJ at all: UTF-16 (binary is found by the count).
bool refuseEncoding(std::string_view text, Diagnostics& diagnostics)
{
  if (text.size() >= 2 && ((text[0] == '\xfe' && text[1] == '\xff') || (text[0] == '\xff' && text[1] == '\xfe')))
  {
    diagnostics.error(1, "UTF-16 text; OBJ must be ASCII or UTF-8");
    return true;
  }
  return false;
}

/// The text cut after a line end near each 1/n of it; later pieces may be empty.
std::vector<std::string_view> cut(std::string_view text, size_t n)
{
  std::vector<std::string_view> pieces;
  size_t begin = 0;
  for (size_t k = 1; k <= n; ++k)
  {
    size_t end = k == n ? text.size() : std::max(begin, text.size() * k / n);
    end = end < text.size() ? text.find('\n', end) : text.size();
    end = end == std::string_view::npos ? text.size() : std::min(end + 1, text.size());
    pieces.push_back(text.substr(begin, end - begin));
    begin = end;
  }
  return pieces;
}

/// Runs `work(k)` for every piece, the first on this thread.
template <typename Work>
void onAllCores(size_t n, const Work& work)
{
  std::vector<std::thread> threads;
  for (size_t k = 1; k < n; ++k)
  {
    threads.emplace_back(work, k);
  }
  work(0);
  for (std::thread& thread : threads)
  {
    thread.join();
  }
}

/// Appends pieces in order into the shared data, renumbering their names, runs and
/// elements as one parse of the whole text would have numbered them.
class Merger
{
public:
  explicit Merger(ObjData& data)
    : Data(data)
  {
  }

  void add(Piece& piece, const PieceStart& start, Diagnostics& report)
  {
    ObjData& local = piece.local;
    std::vector<std::int32_t> materials(local.materialNames.size());
    for (size_t m = 0; m < materials.size(); ++m)
    {
      auto [at, added] =
        this->Materials.emplace(local.materialNames[m], static_cast<std::int32_t>(this->Data.materialNames.size()));
      if (added)
      {
        this->Data.materialNames.push_back(local.materialNames[m]);
        this->Data.materialLines.push_back(local.materialLines[m]);
      }
      materials[m] = at->second;
    }
    std::vector<std::int32_t> parts(local.parts.size());
    for (size_t p = 0; p < parts.size(); ++p)
    {
      auto [at, added] = this->Parts.emplace(std::make_pair(local.parts[p].object, local.parts[p].group),
        static_cast<std::int32_t>(this->Data.parts.size()));
      if (added)
      {
        this->Data.parts.push_back(local.parts[p]);
      }
      parts[p] = at->second;
    }
    for (const Run& run : local.runs)
    {
      this->addRun({ static_cast<std::uint32_t>(run.firstElement + this->Elements), materials[run.material],
        run.smoothing, parts[run.part] });
    }
    this->moveElements(piece, start.before);
    this->addPerVertex(local, start.before.positions);
    this->Data.mtllibs.insert(this->Data.mtllibs.end(), local.mtllibs.begin(), local.mtllibs.end());
    this->Data.skippedElements += local.skippedElements;
    report.append(piece.report);
  }

  void finish()
  {
    this->Data.corners.resize(this->Corners);
    this->Data.elementEnd.resize(this->Elements);
    this->Data.elementKind.resize(this->Elements);
    if (!this->Data.colours.empty())
    {
      this->Data.colours.resize(this->Data.positions.size(), 1.0f); // white for the uncoloured last pieces
    }
  }

private:
  /// A piece's first run holds the state at the cut: the same as the last run's.
  void addRun(const Run& run)
  {
    Run& last = this->Data.runs.back();
    if (last.firstElement == run.firstElement)
    {
      last = run;
    }
    else if (last.material != run.material || last.smoothing != run.smoothing || last.part != run.part)
    {
      this->Data.runs.push_back(run);
    }
  }

  /// The earlier pieces' vertices have no colour (white) and are usable where not said.
  void addPerVertex(const ObjData& local, size_t before)
  {
    if (!local.colours.empty())
    {
      this->Data.colours.resize(3 * before, 1.0f);
      this->Data.colours.insert(this->Data.colours.end(), local.colours.begin(), local.colours.end());
    }
    if (!local.badPositions.empty())
    {
      this->Data.badPositions.resize(before, 0);
      this->Data.badPositions.insert(
        this->Data.badPositions.end(), local.badPositions.begin(), local.badPositions.end());
    }
  }

  /// Closes the gap that skipped elements of earlier pieces left below this one's slots.
  void moveElements(const Piece& piece, const Counts& before)
  {
    const size_t cornerGap = before.corners - this->Corners;
    if (cornerGap > 0)
    {
      Corner* corners = this->Data.corners.data();
      std::memmove(corners + this->Corners, corners + before.corners, piece.corners * sizeof(Corner));
    }
    if (cornerGap > 0 || before.elements != this->Elements)
    {
      std::uint32_t* ends = this->Data.elementEnd.data();
      ElementKind* kinds = this->Data.elementKind.data();
      for (size_t e = 0; e < piece.elements; ++e)
      {
        ends[this->Elements + e] = static_cast<std::uint32_t>(ends[before.elements + e] - cornerGap);
        kinds[this->Elements + e] = kinds[before.elements + e];
      }
    }
    this->Corners += piece.corners;
    this->Elements += piece.elements;
  }

  ObjData& Data;
  std::map<std::string, std::int32_t> Materials{ { "", 0 } };
  std::map<std::pair<std::string, std::string>, std::int32_t> Parts{ { {}, 0 } };
  size_t Elements = 0;
  size_t Corners = 0;
};
}

ObjData parseObj(std::string_view text, Diagnostics& diagnostics, const TextDone& done)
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
  const size_t n = std::max(1u, std::thread::hardware_concurrency());
  const std::vector<std::string_view> pieces = cut(text, n);
  std::vector<PieceCount> counted(n);
  onAllCores(n, [&](size_t k) { counted[k] = count(pieces[k], done); });

  ObjData data;
  std::vector<PieceStart> starts;
  Counts total;
  CutState state;
  for (const PieceCount& piece : counted)
  {
    if (piece.nulLine > 0)
    {
      diagnostics.error(total.lines + piece.nulLine, "binary data (a NUL byte); not an OBJ text file");
      return {};
    }
    starts.push_back({ total, state, &data.badPositions });
    total += piece.counts;
    state.update(piece.state);
  }
  data.positions.resize(3 * total.positions);
  data.texcoords.resize(2 * total.texcoords);
  data.normals.resize(3 * total.normals);
  data.corners.resize(total.corners);
  data.elementEnd.resize(total.elements);
  data.elementKind.resize(total.elements);
  data.materialNames.push_back("");
  data.materialLines.push_back(0);
  data.parts.push_back({});
  data.runs.push_back({ 0, 0, 0, 0 });

  std::vector<Piece> parsed(n);
  const auto parse = [&](size_t k)
  {
    parsed[k] = Piece();
    parsed[k].report.setFile(diagnostics.file());
    parsePiece(pieces[k], starts[k], data, parsed[k], done);
  };
  onAllCores(n, parse);
  Merger merger(data);
  for (size_t k = 0; k < n; ++k)
  {
    if (k > 0 && !data.badPositions.empty())
    {
      parse(k); // again, now that the earlier pieces' unusable vertices are known
    }
    merger.add(parsed[k], starts[k], diagnostics);
  }
  merger.finish();
  return data;
}
}
