// Loading an OBJ model into a renderer, with the importer's warnings printed as lablight's.
#ifndef LabModels_h
#define LabModels_h

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace lablight
{
/// What importActors prints on stderr besides errors.
struct ImportLog
{
  bool warnings = true; // off with --quiet
  bool details = false; // on with --verbose
};

/// Imports an OBJ model into the renderer with vtkLabOBJImporter, printing its warnings
/// as `log` says, and gives its actors; throws Error (bad input) with the importer's line
/// when nothing could be imported.
std::vector<vtkSmartPointer<vtkActor>> importActors(const std::string& path, vtkRenderer* renderer, ImportLog log);
}

#endif
