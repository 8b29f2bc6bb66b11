// Loading models into a renderer and writing what it shows to a PNG.
#ifndef LabRender_h
#define LabRender_h

#include <string>

class vtkRenderer;
class vtkRenderWindow;

namespace lablight
{
/// What importModel prints on stderr besides errors.
struct ImportLog
{
  bool warnings = true; // off with --quiet
  bool details = false; // on with --verbose
};

/// Imports an OBJ model into the renderer with vtkLabOBJImporter, printing its warnings
/// as `log` says; returns the error line when nothing could be imported, else empty.
std::string importModel(const std::string& path, vtkRenderer* renderer, ImportLog log);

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
  /// Renders the window and writes its pixels as 8-bit RGB; returns an error line.
  std::string write(vtkRenderWindow* window);

private:
  std::string Path;
  std::string Temporary;
};
}

#endif
