// vtkLabInstancedMapper: the lab's mapper drawing many placed copies of one geometry in one
// instanced draw call per primitive type, as VTK's glyph helper does: each copy's placement
// (model to world) and its normals' matrix (inverse transpose) are per-instance attributes,
// uploaded when the copies change, so a frame's CPU cost does not grow with the count, and
// when the camera moves: nearest first, for the early depth test (a shadow map's camera keeps
// the scene camera's order).
// The actor's own matrix applies after each placement; its bounds cover every copy. Lab
// shading, maps, shadow maps and picking of the whole actor are vtkLabPolyDataMapper's;
// selections of cells or points, and point picking, are not drawn per copy.
#ifndef vtkLabInstancedMapper_h
#define vtkLabInstancedMapper_h

#include "vtkLabPolyDataMapper.h"

#include <vtkNew.h>
#include <vtkOpenGLBufferObject.h>

#include <array>
#include <map>
#include <vector>

class vtkMatrix4x4;

class LABLIGHTSHADING_EXPORT vtkLabInstancedMapper : public vtkLabPolyDataMapper
{
public:
  static vtkLabInstancedMapper* New();
  vtkTypeMacro(vtkLabInstancedMapper, vtkLabPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Adds a copy placed by `placement` (model to world); none: nothing is drawn.
  void AddInstance(const vtkMatrix4x4* placement);
  vtkIdType GetNumberOfInstances() const { return static_cast<vtkIdType>(this->Instances.size()); }
  /// The placement of copy `i`, in the order added.
  void GetInstance(vtkIdType i, vtkMatrix4x4* placement) const;

  void ReleaseGraphicsResources(vtkWindow* window) override;
  void ComputeBounds() override;

protected:
  vtkLabInstancedMapper();
  ~vtkLabInstancedMapper() override;

  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor) override;
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* actor) override;

private:
  vtkLabInstancedMapper(const vtkLabInstancedMapper&) = delete;
  void operator=(const vtkLabInstancedMapper&) = delete;

  void UploadInstances(const std::array<double, 4>& depth);

  std::vector<std::array<double, 16>> Instances;            // row-major, as vtkMatrix4x4
  vtkTimeStamp InstancesTime;                               // the last change of the copies
  vtkNew<vtkOpenGLBufferObject> MatrixBuffer;               // 16 floats a copy, column-major
  vtkNew<vtkOpenGLBufferObject> NormalBuffer;               // 9 floats a copy, column-major
  vtkTimeStamp UploadTime;                                  // when the buffers were last filled
  std::array<double, 4> SortedFor{};                        // the eye's z row they were sorted by
  std::map<const vtkOpenGLHelper*, vtkTimeStamp> BoundTime; // when each VAO last got them
  std::array<double, 6> InputBounds{};                      // the geometry's bounds that CopiesBounds was made from
  std::array<double, 6> CopiesBounds{};                     // the bounds of every copy
  vtkTimeStamp BoundsTime;                                  // when CopiesBounds was made
};

#endif
