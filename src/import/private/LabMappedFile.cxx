#include "LabMappedFile.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace lablight
{
MappedFile::~MappedFile()
{
  if (this->Data)
  {
    munmap(this->Data, this->Size);
  }
  if (this->File >= 0)
  {
    ::close(this->File);
  }
}

std::string MappedFile::open(const std::filesystem::path& file)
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
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
  {
    return std::string("cannot be read (") + std::strerror(errno) + ")";
  }
  const auto size = std::filesystem::file_size(file, error);
  if (!error && size > 0)
  {
    void* data = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (data != MAP_FAILED)
    {
      this->Data = static_cast<char*>(data);
      this->Size = size;
      madvise(data, size, MADV_SEQUENTIAL);
    }
  }
  this->File = fd;
  return this->Data || size == 0 ? std::string() : "cannot be mapped into memory";
}

size_t MappedFile::read(const char* at, size_t bytes, char* into) const
{
  size_t copied = 0;
  while (copied < bytes)
  {
    const ssize_t got = pread(this->File, into + copied, bytes - copied, at - this->Data + static_cast<off_t>(copied));
    if (got < 0 && errno == EINTR)
    {
      continue;
    }
    if (got <= 0)
    {
      break;
    }
    copied += static_cast<size_t>(got);
  }
  return copied;
}

void MappedFile::release(const char* begin, const char* end) const
{
  const auto page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  const size_t first = (static_cast<size_t>(begin - this->Data) + page - 1) / page * page;
  const size_t last = static_cast<size_t>(end - this->Data) / page * page;
  if (last > first)
  {
    madvise(this->Data + first, last - first, MADV_DONTNEED);
  }
}
}
