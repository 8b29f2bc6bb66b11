// Writing what a renderer shows to a PNG.
#ifndef LabRender_h
#define LabRender_h

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;

namespace lablight
{
/// Writes the image to a PNG at once, through a temporary file; returns an error line.
std::string writePngFile(const std::string& path, vtkImageData* image);

/// Reserves the output PNG before any work: returns an error line when it cannot be
/// written. The image goes to a temporary file beside it and is renamed when complete.
class PngOutput
{
public:
  explicit PngOutput(std::string path);
  ~PngOutput();
  PngOutput(const PngOutput&) = delete;
  PngOutput& operator=(const PngOutput&) = delete;

  std::string reserve();
  /// Writes the image to the reserved file, then renames it; returns an error line.
  std::string write(vtkImageData* image);

private:
  std::string Path;
  std::string Temporary;
};
}

#endif
