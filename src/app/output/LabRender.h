// Loading models into a renderer and writing what it shows to a PNG.
#ifndef LabRender_h
#define LabRender_h

#include "vtkLabOBJImporter.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkActor;
class vtkImageData;
class vtkRenderer;

namespace lablight
{
/// What importActors prints on stderr besides errors, and which maps it reads.
struct ImportLog
{
  bool warnings = true;                                                       // off with --quiet
  bool details = false;                                                       // on with --verbose
  std::int64_t maxTexturePixels = vtkLabOBJImporter::DefaultMaxTexturePixels; // --max-texture-pixels
  std::string textureRoot;                                                    // --texture-root: maps only from there
};

/// Imports an OBJ model into the renderer with vtkLabOBJImporter, printing its warnings
/// as `log` says, and gives its actors; returns the error line when nothing could be
/// imported, else empty.
std::string importActors(
  const std::string& path, vtkRenderer* renderer, ImportLog log, std::vector<vtkSmartPointer<vtkActor>>& actors);

/// Writes the image to a PNG at once, as PngOutput does; returns an error line.
std::string writePngFile(const std::string& path, vtkImageData* image);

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
  /// Writes the image and puts it in place of the target; returns an error line.
  std::string write(vtkImageData* image);

private:
  std::string Path;
  int Anonymous = -1;    // the O_TMPFILE file, once reserved
  std::string Temporary; // the fallback's hidden file, only while it is written
};
}

#endif
