/**
 * vtkLabOBJImporter: imports a Wavefront OBJ model and its MTL materials into a
 * renderer, as VTK's own importers do (SetFileName, SetRenderWindow, Update), without
 * vtkOBJImporter's crashes and losses (shared/notes/vtk91-on-debian.md).
 *
 * One actor per material, all its faces, lines and points merged into one vtkPolyData
 * (points, normals, the "TextureCoordinates" array, "VertexColors" when the file has
 * them, and the cell array "PartId" indexing GetParts()). The material goes onto the
 * vtkProperty: Kd diffuse colour, Ks specular colour, Ns as written (the specular power
 * up to vtkProperty's 128, and whole in vtkLabShading::SHININESS), d opacity (d = 1: the actor is forced opaque, whatever its map's alpha), Ke
 * emissive factor, and the maps as property textures "diffuseTexture",
 * "specularTexture", "normalTex" (bump or norm, with tangents and bitangent signs on the mesh), "emissiveTexture" and "alphaTexture" (map_d); the diffuse
 * map is also the actor's texture, which plain VTK shading multiplies in.
 *
 * Faces are ear-clipped (concave ones and holes joined by a bridge included); one of
 * more than 4096 vertices is fanned from its first vertex instead, with a warning, so
 * that the time stays linear in the file. The text is parsed on vtkSMPTools' threads.
 *
 * Errors: Update never throws or crashes on bad input. When nothing can be imported,
 * GetErrorMessage() is one line, "file: line N: what" (or "file: what"), and no actor
 * is added; after a successful import it is empty. Problems that still let the model
 * through (a missing, corrupt, too large or refused map, a bad face) are GetWarnings(), one line each; skipped
 * unknown keys are GetDetails(), for verbose logging. Nothing is printed.
 */
#ifndef vtkLabOBJImporter_h
#define vtkLabOBJImporter_h

#include "LabLightImportModule.h"
#include "LabObjPart.h"

#include <vtkImporter.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkActor;

class LABLIGHTIMPORT_EXPORT vtkLabOBJImporter : public vtkImporter
{
public:
  static vtkLabOBJImporter* New();
  vtkTypeMacro(vtkLabOBJImporter, vtkImporter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  /// When set, this MTL file is read instead of the OBJ's `mtllib` files.
  vtkSetStringMacro(FileNameMTL);
  vtkGetStringMacro(FileNameMTL);
  /// A folder where maps are looked for when they are not beside their MTL file.
  vtkSetStringMacro(TexturePath);
  vtkGetStringMacro(TexturePath);
  /// The largest map, in pixels (width x height), read from its header before it is
  /// decoded: a larger one is refused with a warning. Default 268435456 (16384x16384,
  /// 1 GiB as RGBA).
  static constexpr vtkIdType DefaultMaxTexturePixels = vtkIdType(16384) * 16384;
  vtkSetClampMacro(MaxTexturePixels, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaxTexturePixels, vtkIdType);
  /// When set, a map whose file lies outside this folder (once `..` and symbolic links
  /// are resolved) is refused with a warning: for services that render uploaded models.
  vtkSetStringMacro(TextureRoot);
  vtkGetStringMacro(TextureRoot);

  const std::string& GetErrorMessage() const { return this->ErrorMessage; }
  const std::vector<std::string>& GetWarnings() const { return this->Warnings; }
  const std::vector<std::string>& GetDetails() const { return this->Details; }
  /// The (o, g) names of the file, indexed by each cell's "PartId".
  const std::vector<lablight::obj::Part>& GetParts() const { return this->Parts; }
  /// The actors of the last import, one per material, in the order of first use.
  const std::vector<vtkSmartPointer<vtkActor>>& GetImportedActors() const { return this->Actors; }

  std::string GetOutputsDescription() override;

protected:
  vtkLabOBJImporter();
  ~vtkLabOBJImporter() override;

  int ImportBegin() override;
  void ImportActors(vtkRenderer* renderer) override;

private:
  vtkLabOBJImporter(const vtkLabOBJImporter&) = delete;
  void operator=(const vtkLabOBJImporter&) = delete;

  char* FileName = nullptr;
  char* FileNameMTL = nullptr;
  char* TexturePath = nullptr;
  vtkIdType MaxTexturePixels = DefaultMaxTexturePixels;
  char* TextureRoot = nullptr;
  std::string ErrorMessage;
  std::vector<std::string> Warnings;
  std::vector<std::string> Details;
  std::vector<lablight::obj::Part> Parts;
  std::vector<vtkSmartPointer<vtkActor>> Actors;
};

#endif
