// A file mapped into memory read-only: counted and parsed through copies read with pread,
// in place only where a copy fails or a line is longer than a copy, and the pages parsed
// in place handed back so that they do not add to the process's peak memory.
#ifndef LabMappedFile_h
#define LabMappedFile_h

#include <filesystem>
#include <string>
#include <string_view>

namespace lablight
{
class MappedFile
{
public:
  MappedFile() = default;
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  /// Maps `file`; returns why it could not ("does not exist", ...), or empty.
  std::string open(const std::filesystem::path& file);
  std::string_view text() const { return { this->Data, this->Size }; }
  /// Drops the whole pages within [begin, end) from memory (read again if touched).
  void release(const char* begin, const char* end) const;
  /// Copies `bytes` of the text at `at` into `into` without touching the mapping (pread);
  /// returns how many it copied.
  size_t read(const char* at, size_t bytes, char* into) const;

private:
  char* Data = nullptr;
  size_t Size = 0;
  int File = -1;
};
}

#endif
