// Reading what VTK reads: datasets (.vtp .vtu .vts .vtr .vti .vtk .vtm .stl .ply) and other
// tools' scenes (.gltf .glb .3ds .wrl), with VTK's errors turned into one line naming the file.
#ifndef LabDataFiles_h
#define LabDataFiles_h

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkActor;
class vtkDataSet;
class vtkLight;
class vtkRenderer;

namespace lablight
{
/// The path's extension in lower case, with its dot (".vtu"), or empty.
std::string lowerExtension(const std::string& path);
/// Whether lablight reads the path, by its extension, as a dataset.
bool isDataFile(const std::string& path);
/// Whether it reads it as another tool's scene, through a VTK importer.
bool isImportedScene(const std::string& path);

/// The file's datasets: one, or every non-empty block of a .vtm. Throws Error (bad input)
/// naming the file when it cannot be read or holds no cells.
std::vector<vtkSmartPointer<vtkDataSet>> readDataFile(const std::string& path);

/// Another tool's scene: its actors, in the renderer, and its lights, taken out of it.
struct ImportedScene
{
  std::vector<vtkSmartPointer<vtkActor>> actors;
  std::vector<vtkSmartPointer<vtkLight>> lights;
};

/// Imports another tool's scene into the renderer (the first of its window); its lights are
/// given back, not left in the renderer. Throws Error naming the file when nothing could
/// be imported.
ImportedScene importScene(const std::string& path, vtkRenderer* renderer);
}

#endif
