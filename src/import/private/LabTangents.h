// Per-point tangents of a triangle mesh, the direction of increasing u on the surface, for
// normal maps (lab8-lighting.md). Written here because VTK 9.1's vtkPolyDataTangents reads
// cells from threads through vtkCellArray's shared scratch buffer and crashes at random.
#ifndef LabTangents_h
#define LabTangents_h

#include <vtkSmartPointer.h>

class vtkFloatArray;
class vtkPolyData;

namespace lablight::obj
{
/// The tangents of the mesh's points (its triangles, normals and 2D texture coordinates):
/// each triangle's du direction summed at its corners, made perpendicular to the normal and
/// unit; a point no textured triangle gives one gets any unit vector across its normal.
vtkSmartPointer<vtkFloatArray> pointTangents(vtkPolyData* mesh);
}

#endif
