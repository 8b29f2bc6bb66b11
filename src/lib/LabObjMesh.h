// The elements of one material merged into one vtkPolyData: a point per distinct
// (position, texture coordinate, normal), triangles, lines and vertex cells.
#ifndef LabObjMesh_h
#define LabObjMesh_h

#include "LabObjParse.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace lablight::obj
{
/// Array names on the polydata (the texture coordinates are also its active TCoords,
/// the colours its scalars), and the cell array naming each cell's part.
constexpr const char* texcoordArrayName = "TextureCoordinates";
constexpr const char* colourArrayName = "VertexColors";
constexpr const char* partArrayName = "PartId";

/// The mesh of `material`, or null when no element uses it. Normals come from the
/// file, or are computed per smoothing group (flat where the group is 0).
vtkSmartPointer<vtkPolyData> buildMesh(const ObjData& data, std::int32_t material);

/// When the file has vertices but no elements: all of them as vertex cells.
vtkSmartPointer<vtkPolyData> buildPointCloud(const ObjData& data);
}

#endif
