// Writing what a renderer shows to a PNG.
#ifndef LabRender_h
#define LabRender_h

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;

namespace lablight
{
/// Writes the image to a PNG at once, as PngOutput does; returns an error line.
std::string writePngFile(const std::string& path, vtkImageData* image);

/// Writes any bytes (a report) the same way; returns an error line.
std::string writeFileAtomically(const std::string& path, const std::string& bytes);

/// Reserves the output PNG before any work: returns an error line when it cannot be
/// written, or when the target exists and is no regular file (a directory, a device, a
/// FIFO). The image goes to an anonymous file in the target's folder (O_TMPFILE), given
/// its name only once complete and flushed, so a crash, a kill or a full disk leaves the
/// old target as it was and nothing beside it. Where the file system has no O_TMPFILE, a
/// hidden temporary is made only while writing, and removed on every way out.
class PngOutput
{
public:
  explicit PngOutput(std::string path);
  ~PngOutput();
  PngOutput(const PngOutput&) = delete;
  PngOutput& operator=(const PngOutput&) = delete;

  std::string reserve();
  /// Writes the image (8-bit RGB, as snapshot gives) and puts it in place of the target;
  /// returns an error line.
  std::string write(vtkImageData* image);
  /// Writes these bytes as write does an image's.
  std::string writeBytes(const unsigned char* data, size_t size);

private:
  std::string Path;
  int Anonymous = -1;    // the O_TMPFILE file, once reserved
  std::string Temporary; // the fallback's hidden file, only while it is written
};
}

#endif
