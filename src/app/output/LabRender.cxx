#include "LabRender.h"

#include <vtkImageData.h>

#include <png.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

namespace fs = std::filesystem;

namespace lablight
{
namespace
{
std::string cannotWrite(const std::string& path, int error)
{
  return path + ": cannot be written (" + std::strerror(error) + ")";
}

fs::path folderOf(const std::string& path)
{
  const fs::path folder = fs::path(path).parent_path();
  return folder.empty() ? fs::path(".") : folder;
}

void appendPng(png_structp png, png_bytep data, size_t size)
{
  auto* bytes = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  bytes->insert(bytes->end(), data, data + size);
}

// The 8-bit RGB image as a PNG, its rows from the top (VTK's first row is the bottom one).
// zlib's level 1 on rows filtered by "up", not VTK's writer's level 5 on libpng's adaptive
// filters: a 1280x720 render in about 12 ms, not 47, and some 15% larger. Every PNG lablight
// writes is written here, so that a batch worker and a process give the same bytes.
bool encodePng(vtkImageData* image, std::vector<unsigned char>& bytes)
{
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info || setjmp(png_jmpbuf(png)))
  {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  const int* size = image->GetDimensions();
  png_set_write_fn(png, &bytes, appendPng, nullptr);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(size[0]), static_cast<png_uint_32>(size[1]), 8,
    PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
  for (int row = size[1] - 1; row >= 0; --row)
  {
    png_write_row(png, pixels + static_cast<size_t>(row) * size[0] * 3);
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Writes all the bytes and flushes them to the disk (a full disk shows here); returns errno or 0.
int writeAll(int fd, const unsigned char* bytes, size_t size)
{
  while (size > 0)
  {
    const ssize_t written = ::write(fd, bytes, size);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      return written < 0 ? errno : ENOSPC;
    }
    bytes += written;
    size -= static_cast<size_t>(written);
  }
  return fsync(fd) == 0 ? 0 : errno;
}

// A name beside the target for a moment, when the target exists (linkat cannot replace it).
std::string hiddenName(const std::string& path)
{
  const fs::path target(path);
  return (folderOf(path) / ("." + target.filename().string() + "." + std::to_string(getpid()) + ".tmp")).string();
}
}

PngOutput::PngOutput(std::string path)
  : Path(std::move(path))
{
}

PngOutput::~PngOutput()
{
  if (this->Anonymous >= 0)
  {
    close(this->Anonymous); // the anonymous file goes with it
  }
  if (!this->Temporary.empty())
  {
    unlink(this->Temporary.c_str());
  }
}

std::string PngOutput::reserve()
{
  const fs::path target(this->Path);
  if (target.filename().empty())
  {
    return this->Path + ": not a file name";
  }
  struct stat existing = {};
  if (stat(this->Path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode))
  {
    // Never replaced: /dev/full, a FIFO, a socket would become a PNG (as root, even a device).
    return this->Path + (S_ISDIR(existing.st_mode) ? ": is a directory" : ": exists and is not a regular file");
  }
  const std::string folder = folderOf(this->Path).string();
  this->Anonymous = open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (this->Anonymous >= 0)
  {
    return {};
  }
  if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL)
  {
    return cannotWrite(this->Path, errno);
  }
  // No O_TMPFILE here: the fallback's temporary is made only when the image is ready.
  if (access(folder.c_str(), W_OK | X_OK) != 0)
  {
    return cannotWrite(this->Path, errno);
  }
  return {};
}

std::string PngOutput::write(vtkImageData* image)
{
  std::vector<unsigned char> bytes;
  if (!encodePng(image, bytes))
  {
    return this->Path + ": writing the PNG failed";
  }
  return this->writeBytes(bytes.data(), bytes.size());
}

std::string PngOutput::writeBytes(const unsigned char* data, size_t size)
{
  if (this->Anonymous < 0)
  {
    this->Temporary = (folderOf(this->Path) / ("." + fs::path(this->Path).filename().string() + ".XXXXXX")).string();
    const int fd = mkstemp(this->Temporary.data());
    if (fd < 0)
    {
      const int error = errno;
      this->Temporary.clear();
      return cannotWrite(this->Path, error);
    }
    const mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask); // mkstemp makes 0600; the PNG gets a file's usual mode
    const int error = writeAll(fd, data, size);
    close(fd);
    if (error != 0 || std::rename(this->Temporary.c_str(), this->Path.c_str()) != 0)
    {
      return cannotWrite(this->Path, error != 0 ? error : errno);
    }
    this->Temporary.clear();
    return {};
  }
  if (const int error = writeAll(this->Anonymous, data, size); error != 0)
  {
    return cannotWrite(this->Path, error);
  }
  // The anonymous file gets the target's name: straight away where there is none yet,
  // else under a hidden name for the moment of a rename over the old one.
  const std::string self = "/proc/self/fd/" + std::to_string(this->Anonymous);
  const auto link = [&](const std::string& name)
  {
    return linkat(AT_FDCWD, self.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0 ||
      (errno == ENOENT && linkat(this->Anonymous, "", AT_FDCWD, name.c_str(), AT_EMPTY_PATH) == 0); // no /proc
  };
  if (!link(this->Path))
  {
    if (errno != EEXIST)
    {
      return cannotWrite(this->Path, errno);
    }
    const std::string hidden = hiddenName(this->Path);
    unlink(hidden.c_str()); // left by a process of this id killed in that moment
    if (!link(hidden))
    {
      return cannotWrite(this->Path, errno);
    }
    if (std::rename(hidden.c_str(), this->Path.c_str()) != 0)
    {
      const int error = errno;
      unlink(hidden.c_str());
      return cannotWrite(this->Path, error);
    }
  }
  close(this->Anonymous);
  this->Anonymous = -1;
  return {};
}
}

namespace lablight
{
std::string writePngFile(const std::string& path, vtkImageData* image)
{
  PngOutput output(path);
  std::string why = output.reserve();
  return why.empty() ? output.write(image) : why;
}

std::string writeFileAtomically(const std::string& path, const std::string& bytes)
{
  PngOutput output(path);
  std::string why = output.reserve();
  return why.empty() ? output.writeBytes(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()) : why;
}
}
