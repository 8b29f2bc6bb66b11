/**
 * vtkLabSceneImporter: another tool's scene (.gltf, .glb, .3ds, .wrl) into a renderer, as
 * VTK's own importers do (SetFileName, SetRenderWindow, Update), ready for the lab shading:
 * glTF through vtkLabGLTFImporter (its materials the lab's), 3DS through vtk3DSImporter
 * (normals computed), VRML through vtkVRMLImporter. The file's lights that are on become
 * vtkLabLights in the renderer, as lablight makes them (lablight::importedLights): in world
 * space (a glTF node's transform applied), colour times intensity, the file's attenuation
 * and cones, and the lab's strengths, the default ambient shared among them.
 *
 * Errors: Update never throws on bad input. When nothing could be imported (a missing or
 * unreadable file, VTK's error, no meshes), GetErrorMessage() is one line, "file: cannot
 * be imported: what", and nothing of the file is left in the renderer; after a successful
 * import it is empty. VTK's warnings are GetWarnings(), one line each. Nothing is printed.
 */
#ifndef vtkLabSceneImporter_h
#define vtkLabSceneImporter_h

#include "LabLightImportModule.h"

#include <vtkImporter.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkActor;
class vtkLight;

class LABLIGHTIMPORT_EXPORT vtkLabSceneImporter : public vtkImporter
{
public:
  static vtkLabSceneImporter* New();
  vtkTypeMacro(vtkLabSceneImporter, vtkImporter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);

  /// Whether the path names a scene it imports, by its extension (in any case).
  static bool CanReadFile(const char* path);

  const std::string& GetErrorMessage() const { return this->ErrorMessage; }
  const std::vector<std::string>& GetWarnings() const { return this->Warnings; }
  /// The actors and (lab) lights of the last import, in the renderer.
  const std::vector<vtkSmartPointer<vtkActor>>& GetImportedActors() const { return this->Actors; }
  const std::vector<vtkSmartPointer<vtkLight>>& GetImportedLights() const { return this->Lights; }

protected:
  vtkLabSceneImporter() = default;
  ~vtkLabSceneImporter() override;

  int ImportBegin() override;
  void ImportActors(vtkRenderer* renderer) override; // the whole import, by VTK's importer

private:
  vtkLabSceneImporter(const vtkLabSceneImporter&) = delete;
  void operator=(const vtkLabSceneImporter&) = delete;

  /// Puts the lab's lights in place of the file's.
  void MakeLightsTheLabs(vtkRenderer* renderer);

  char* FileName = nullptr;
  std::string ErrorMessage;
  std::vector<std::string> Warnings;
  std::vector<vtkSmartPointer<vtkActor>> Actors;
  std::vector<vtkSmartPointer<vtkLight>> Lights;
};

#endif
