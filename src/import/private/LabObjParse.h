// Parsing the text of an OBJ file into ObjData: cut into pieces at line ends, each
// piece counted and then parsed on its own thread, the pieces merged in order.
#ifndef LabObjParse_h
#define LabObjParse_h

#include "LabObjCount.h"
#include "LabObjData.h"
#include "LabObjDiagnostics.h"

#include <cstddef>
#include <string_view>
#include <vector>

namespace lablight::obj
{
struct ParseOptions
{
  /// How many pieces the text is cut into; 0: one per thread vtkSMPTools runs, each of
  /// at least 16 MiB (a smaller text is one piece, parsed on the calling thread).
  size_t pieces = 0;
  /// Hears of the text already parsed, so that its pages can be dropped.
  TextDone done;
  /// Copies of the text for the count and the parse (a mapped file's, read with pread), or none.
  TextReader read;
  /// Bytes copied at a time with `read`.
  size_t window = copyWindow;
};

/// Parses OBJ text; problems go to `diagnostics` (an error when the text cannot be OBJ),
/// the same for any number of pieces: as a parse line by line would give them.
ObjData parseObj(std::string_view text, Diagnostics& diagnostics, const ParseOptions& options = {});

/// The text cut into n pieces, each ending after the first line end at or after k/n of
/// the text (the last at its end); later pieces may be empty.
std::vector<std::string_view> cutIntoPieces(std::string_view text, size_t n);
}

#endif
