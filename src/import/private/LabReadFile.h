// A whole file read into memory at once: parsing from memory is much faster than
// parsing from a stream.
#ifndef LabReadFile_h
#define LabReadFile_h

#include <filesystem>
#include <string>

namespace lablight
{
/// Reads `file` into `text`; returns why it could not ("does not exist", ...), or empty.
std::string readFile(const std::filesystem::path& file, std::string& text);
}

#endif
