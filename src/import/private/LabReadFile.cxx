#include "LabReadFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace lablight
{
std::string readFile(const std::filesystem::path& file, std::string& text)
{
  std::error_code error;
  if (!std::filesystem::exists(file, error))
  {
    return "does not exist";
  }
  if (!std::filesystem::is_regular_file(file, error))
  {
    return "is not a regular file";
  }
  std::unique_ptr<FILE, int (*)(FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!in)
  {
    return std::string("cannot be read (") + std::strerror(errno) + ")";
  }
  const auto size = std::filesystem::file_size(file, error);
  text.resize(error ? 0 : size);
  if (std::fread(text.data(), 1, text.size(), in.get()) != text.size())
  {
    return "cannot be read (short read)";
  }
  return {};
}
}
