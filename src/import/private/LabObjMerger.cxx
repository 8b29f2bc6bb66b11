#include "LabObjMerger.h"

#include <cstring>

namespace lablight::obj
{
Merger::Merger(ObjData& data)
  : Data(data)
  , Materials(data.materialNames)
  , Parts(data.parts)
{
}

void Merger::add(Piece& piece, const PieceStart& start, Diagnostics& report)
{
  ObjData& local = piece.local;
  std::vector<std::int32_t> materials(local.materialNames.size());
  for (size_t m = 0; m < materials.size(); ++m)
  {
    bool added = false;
    materials[m] = this->Materials.number(local.materialNames[m], added);
    if (added)
    {
      this->Data.materialLines.push_back(local.materialLines[m]);
    }
  }
  std::vector<std::int32_t> parts(local.parts.size());
  for (size_t p = 0; p < parts.size(); ++p)
  {
    bool added = false;
    parts[p] = this->Parts.number(local.parts[p], added);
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

void Merger::finish()
{
  this->Data.corners.resize(this->Corners);
  this->Data.elementEnd.resize(this->Elements);
  this->Data.elementKind.resize(this->Elements);
  if (!this->Data.colours.empty())
  {
    this->Data.colours.resize(this->Data.positions.size(), 1.0f); // white for the uncoloured last pieces
  }
}

/// A piece's first run holds the state at the cut: the same as the last run's.
void Merger::addRun(const Run& run)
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
void Merger::addPerVertex(const ObjData& local, size_t before)
{
  if (!local.colours.empty())
  {
    this->Data.colours.resize(3 * before, 1.0f);
    this->Data.colours.insert(this->Data.colours.end(), local.colours.begin(), local.colours.end());
  }
  if (!local.badPositions.empty())
  {
    this->Data.badPositions.resize(before, 0);
    this->Data.badPositions.insert(this->Data.badPositions.end(), local.badPositions.begin(), local.badPositions.end());
  }
}

/// Closes the gap that skipped elements of earlier pieces left below this one's slots.
void Merger::moveElements(const Piece& piece, const Counts& before)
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
}
