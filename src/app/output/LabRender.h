// Loading models into a renderer and writing what it shows to a PNG.
#ifndef LabRender_h
#define LabRender_h

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkActor;
class vtkImageData;
class vtkRenderer;

namespace lablight
{
/// What importModel prints on stderr besides errors.
struct ImportLog
{
  bool warnings = true; // off with --quiet
  bool details = false; // on with --verbose
};

/// Imports an OBJ model into the renderer with vtkLabOBJImporter, printing its warnings
/// as `log` says, and gives its actors; returns the error line when nothing could be
/// imported, else empty.
std::string importActors(
  const std::string& path, vtkRenderer* renderer, ImportLog log, std::vector<vtkSmartPointer<vtkActor>>& actors);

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
