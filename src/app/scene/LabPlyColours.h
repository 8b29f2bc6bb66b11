// A PLY file's float vertex colours (0 to 1), read by the lab: VTK's PLY reader casts them to
// bytes unscaled (9.1: 0 or 1) or not at all (9.3: all 0), so the reader's colours are replaced.
#ifndef LabPlyColours_h
#define LabPlyColours_h

#include <string>
#include <vector>

class vtkDataSet;

namespace lablight
{
/// Each vertex's red, green, blue (and alpha, when the file has it) in 0..1, one vertex after
/// another, where the file's vertex colours are float or double; empty otherwise, or where
/// the file cannot be read so (plyProblem says why).
std::vector<double> plyFloatColours(const std::string& path, int& components);

/// The reader's point colours of `data` (bytes) set to those colours, scaled to 0..255.
void setPlyFloatColours(vtkDataSet* data, const std::vector<double>& colours, int components);
}

#endif
