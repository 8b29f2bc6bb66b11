// Per-point tangents of a triangle mesh, the direction of increasing u on the surface, and
// the sign of each point's bitangent, for normal maps (lab8-lighting.md). Written here
// because VTK 9.1's vtkPolyDataTangents reads cells from threads through vtkCellArray's
// shared scratch buffer and crashes at random.
#ifndef LabTangents_h
#define LabTangents_h

#include <vtkSmartPointer.h>

class vtkFloatArray;
class vtkPolyData;

namespace lablight::obj
{
/// The point-data array of bitangent signs that the lab shading reads (LabShaderCode.h's
/// bitangentSignArray, a private header of LabLight::Shading): +1 where the bitangent, the
/// direction of increasing v, is cross(N, T), -1 where the texture coordinates are mirrored
/// and it is -cross(N, T).
inline constexpr const char* bitangentSignName = "BitangentSign";

/// Gives the mesh (its triangles, normals and 2D texture coordinates) its point tangents:
/// each triangle's du direction summed at its corners, made perpendicular to the normal and
/// unit (a point no textured triangle gives one gets any unit vector across its normal);
/// and its bitangent signs: the side of cross(N, T) that the summed dv directions lie on.
/// `vDown`: v runs down the image, as glTF's does (VTK's importer draws with 1 - v), so the
/// signs are those of 1 - v.
void addPointTangents(vtkPolyData* mesh, bool vDown = false);

}

#endif
