// The elements of one material merged into one vtkPolyData: a point per distinct
// (position, texture coordinate, normal), triangles, lines and vertex cells.
#ifndef LabObjMesh_h
#define LabObjMesh_h

#include "LabObjData.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkPolyData;

namespace lablight::obj
{
/// Array names on the polydata (the texture coordinates are also its active TCoords,
/// the colours its scalars), and the cell array naming each cell's part.
constexpr const char* texcoordArrayName = "TextureCoordinates";
constexpr const char* colourArrayName = "VertexColors";
constexpr const char* partArrayName = "PartId";

/// The mesh of each material, in order, or null where no element uses it; built on all
/// cores. Normals come from the file, or are computed per smoothing group (flat where
/// the group is 0). `fanned` counts the polygons of more than earClippingLimit corners that
/// are not simple, fanned from their first corner (LabTriangulate.h).
std::vector<vtkSmartPointer<vtkPolyData>> buildMeshes(const ObjData& data, size_t& fanned);

/// When the file has vertices but no elements: all of them as vertex cells.
vtkSmartPointer<vtkPolyData> buildPointCloud(const ObjData& data);
}

#endif
