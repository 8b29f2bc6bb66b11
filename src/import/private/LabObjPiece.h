// One piece of OBJ text (whole lines) parsed by one thread: its vertices and elements go
// straight into their slots of the shared arrays, the rest into its own ObjData.
#ifndef LabObjPiece_h
#define LabObjPiece_h

#include "LabObjCount.h"
#include "LabObjDiagnostics.h"

namespace lablight::obj
{
/// Where a piece starts: what the text before it holds, and the state it leaves.
struct PieceStart
{
  Counts before; // the slots of the earlier pieces (elements and corners: at most)
  CutState state;
  const std::vector<std::uint8_t>* earlierBad; // badPositions of the earlier pieces
};

struct Piece
{
  ObjData local;       // runs, names, colours and badPositions of its own vertices
  size_t elements = 0; // written from before.elements on
  size_t corners = 0;  // written from before.corners on
  Diagnostics report;
};

/// Parses `text` into `shared` (sized for all pieces) and `piece`; with `read`, from copies
/// of it, as the count reads them.
void parsePiece(std::string_view text, const PieceStart& start, ObjData& shared, Piece& piece, const TextDone& done,
  const TextReader& read = {}, size_t window = copyWindow);
}

#endif
