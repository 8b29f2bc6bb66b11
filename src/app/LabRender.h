// Loading models into a renderer and writing what it shows to a PNG.
#ifndef LabRender_h
#define LabRender_h

#include <string>

class vtkRenderer;
class vtkRenderWindow;

namespace lablight
{
/// Imports an OBJ model into the renderer; returns an error line, or empty on success.
std::string importModel(const std::string& path, vtkRenderer* renderer);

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
