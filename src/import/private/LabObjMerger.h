// The pieces of one parse joined in order into the shared data, numbered as one parse of
// the whole text would have numbered them.
#ifndef LabObjMerger_h
#define LabObjMerger_h

#include "LabObjNumbering.h"
#include "LabObjPiece.h"

namespace lablight::obj
{
class Merger
{
public:
  /// `data` holds the arrays sized for all pieces, and the names "" and part 0.
  explicit Merger(ObjData& data);

  /// Appends piece k (pieces go in order); its diagnostics go to `report`.
  void add(Piece& piece, const PieceStart& start, Diagnostics& report);
  /// Trims the arrays to what the pieces wrote.
  void finish();

private:
  void addRun(const Run& run);
  void addPerVertex(const ObjData& local, size_t before);
  void moveElements(const Piece& piece, const Counts& before);

  ObjData& Data;
  Numbering<std::string> Materials;
  Numbering<Part, PartOrder> Parts;
  size_t Elements = 0;
  size_t Corners = 0;
};
}

#endif
