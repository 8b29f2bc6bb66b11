// What VTK 9.1's STL and PLY readers do not check: that the file holds what its header
// declares. Its PLY reader crashes on a short binary file, and its STL reader draws a
// truncated binary file's first triangles without a word.
#ifndef LabFileChecks_h
#define LabFileChecks_h

#include <string>

namespace lablight
{
/// Why the STL file cannot be what it says ("its header declares 96 triangles, the file holds 40"), or empty.
std::string stlProblem(const std::string& path);
/// Why the PLY file's header is bad or its body is shorter than the header declares, or empty.
std::string plyProblem(const std::string& path);
}

#endif
