#include "LabObjParse.h"

#include "LabObjMerger.h"

#include <vtkSMPTools.h>

#include <algorithm>

namespace lablight::obj
{
namespace
{
/// Runs `work(k)` for every piece k, each piece its own task. Debian's VTK 9.1 runs
/// vtkSMPTools on TBB (also built: STDThread and Sequential, VTK_SMP_BACKEND_IN_USE).
template <typename Work>
void forEachPiece(size_t n, const Work& work)
{
  if (n == 1)
  {
    work(0); // no thread pool started for it
    return;
  }
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), 1,
    [&work](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType k = first; k < last; ++k)
      {
        work(static_cast<size_t>(k));
      }
    });
}

/// The smallest piece given a thread of its own: TBB's threads, once started, cost more
/// than they save on a small file (100k triangles, 9.5 MB: 30.2 MiB peak with them, 26.3
/// without them and the meshes' threads, and as fast under load).
constexpr size_t minimumPiece = 16 << 20;

/// One piece per thread vtkSMPTools runs, each of at least minimumPiece bytes.
size_t numberOfPieces(size_t bytes)
{
  if (bytes < 2 * minimumPiece)
  {
    return 1; // not even asking for the threads, which would start them
  }
  const size_t threads = static_cast<size_t>(std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads()));
  return std::min(threads, bytes / minimumPiece);
}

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

}

std::vector<std::string_view> cutIntoPieces(std::string_view text, size_t n)
{
  std::vector<std::string_view> pieces;
  size_t begin = 0;
  for (size_t k = 1; k <= n; ++k)
  {
    size_t end = k == n ? text.size() : std::max(begin, text.size() / n * k + text.size() % n * k / n);
    end = end < text.size() ? text.find('\n', end) : text.size();
    end = end == std::string_view::npos ? text.size() : std::min(end + 1, text.size());
    pieces.push_back(text.substr(begin, end - begin));
    begin = end;
  }
  return pieces;
}

ObjData parseObj(std::string_view text, Diagnostics& diagnostics, const ParseOptions& options)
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
  const size_t n = std::min(options.pieces > 0 ? options.pieces : numberOfPieces(text.size()), text.size());
  const TextDone& done = options.done;
  const std::vector<std::string_view> pieces = cutIntoPieces(text, n);
  std::vector<PieceCount> counted(n);
  forEachPiece(n, [&](size_t k) { counted[k] = count(pieces[k], done, options.read, options.window); });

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
  if (const std::string why = beyondLimits(total); !why.empty())
  {
    diagnostics.error(0, why);
    return {};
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
    parsePiece(pieces[k], starts[k], data, parsed[k], done, options.read, options.window);
  };
  forEachPiece(n, parse);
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
