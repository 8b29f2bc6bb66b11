// What the file-reading fuzz targets share: one private temporary folder per fuzzing
// process (removed at exit), and writing the fuzzed bytes into a file there.
#ifndef LabFuzzFiles_h
#define LabFuzzFiles_h

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace labfuzz
{
/// This process's own folder (so that -fork and -jobs workers never share files).
inline const std::filesystem::path& folder()
{
  static const std::filesystem::path made = []
  {
    std::string pattern = (std::filesystem::temp_directory_path() / "lablight-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
    {
      std::abort();
    }
    std::atexit(
      []
      {
        std::error_code ignored;
        std::filesystem::remove_all(folder(), ignored);
      });
    return std::filesystem::path(pattern);
  }();
  return made;
}

/// Writes `bytes` to `name` in folder(), replacing what was there; returns its path.
inline std::filesystem::path writeFile(const std::string& name, std::string_view bytes)
{
  const std::filesystem::path path = folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush())
  {
    std::abort(); // a full /tmp is no finding: stop rather than fuzz nothing
  }
  return path;
}

inline std::string_view bytesOf(const std::uint8_t* data, std::size_t size)
{
  return { reinterpret_cast<const char*>(data), size };
}
}

#endif
