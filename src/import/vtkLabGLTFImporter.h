/**
 * vtkLabGLTFImporter: VTK's glTF importer, with what VTK 9.1 drops put back and its
 * materials made the lab's (shared/lab8-lighting.md, "glTF materials").
 *
 * vtkGLTFImporter 9.1 reads a material's emissive and normal textures only when it also has
 * a base-colour texture: here every material keeps both. A primitive with a normal map and
 * no TANGENT gets the lab's own tangents (VTK 9.1's vtkPolyDataTangents crashes at random);
 * the file's TANGENT is used as given, with the w that VTK drops kept as the bitangent's sign
 * (the point array "BitangentSign", which the lab shading reads). glTF's lights sit at their node's origin, shining
 * down its -z (VTK 9.1 leaves them at vtkLight's default (0, 0, 1)). Each PBR material
 * becomes the lab's (Kd, Ks, Ns, emission and maps, LabPbrMaterial.h), its factors marked
 * linear (vtkLabShading::LINEAR_FACTORS), its base-colour and emissive maps read as stored
 * so that the sRGB look decodes them as it decodes map_Kd.
 */
#ifndef vtkLabGLTFImporter_h
#define vtkLabGLTFImporter_h

#include "LabLightImportModule.h"

#include <vtkGLTFImporter.h>

class LABLIGHTIMPORT_EXPORT vtkLabGLTFImporter : public vtkGLTFImporter
{
public:
  static vtkLabGLTFImporter* New();
  vtkTypeMacro(vtkLabGLTFImporter, vtkGLTFImporter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkLabGLTFImporter() = default;
  ~vtkLabGLTFImporter() override = default;

  void ImportActors(vtkRenderer* renderer) override;
  void ImportLights(vtkRenderer* renderer) override;

private:
  vtkLabGLTFImporter(const vtkLabGLTFImporter&) = delete;
  void operator=(const vtkLabGLTFImporter&) = delete;
};

#endif
