// Loading an OBJ model into a renderer, with the importer's warnings printed as lablight's.
#ifndef LabModels_h
#define LabModels_h

#include "vtkLabOBJImporter.h"

#include <vtkSmartPointer.h>

#include <cstdint>

#include <string>
#include <vector>

class vtkActor;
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

/// The log of --quiet: errors only.
inline ImportLog quietImport()
{
  ImportLog log;
  log.warnings = false;
  return log;
}

/// Imports an OBJ model into the renderer with vtkLabOBJImporter, printing its warnings
/// as `log` says, and gives its actors; throws Error (bad input) with the importer's line
/// when nothing could be imported.
std::vector<vtkSmartPointer<vtkActor>> importActors(const std::string& path, vtkRenderer* renderer, ImportLog log);
}

#endif
