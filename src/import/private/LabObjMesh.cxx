#include "LabObjMesh.h"

#include "LabHugePages.h"
#include "LabObjCells.h"
#include "LabTriangulate.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace lablight::obj
{
namespace
{
// How a point's normal is told apart: a file normal's index (0 to 2^31 - 1), none
// (lines and points without vn), one per smoothing group (-3 down to -2 - (2^32 - 1)),
// or one per flat face (from the lowest value up: elements are fewer than 2^32).
constexpr std::int64_t noNormal = -1;

/// Fewer corners are built on the calling thread: TBB's threads cost more than they save
/// on a small file (see LabObjParse.cxx's minimumPiece).
constexpr size_t minimumCornersInParallel = 1 << 20;

std::int64_t normalKey(const Corner& corner, ElementKind kind, std::uint32_t smoothing, size_t element)
{
  if (corner.normal >= 0)
  {
    return corner.normal;
  }
  if (kind != ElementKind::Face)
  {
    return noNormal;
  }
  if (smoothing != 0)
  {
    return -2 - static_cast<std::int64_t>(smoothing);
  }
  return std::numeric_limits<std::int64_t>::min() + static_cast<std::int64_t>(element);
}

class MeshBuilder
{
public:
  explicit MeshBuilder(const ObjData& data)
    : Data(data)
    , FirstPoint(data.numberOfPositions(), -1)
  {
  }

  vtkSmartPointer<vtkPolyData> build(std::int32_t material)
  {
    this->forEachElement(material,
      [this](size_t, std::uint32_t begin, std::uint32_t end, ElementKind kind, std::int32_t)
      {
        const vtkIdType n = end - begin;
        this->Corners += static_cast<size_t>(n);
        switch (kind)
        {
          case ElementKind::Face:
            this->Triangles += n - 2;
            break;
          case ElementKind::Line:
            ++this->Lines;
            this->LineIds += n;
            break;
          case ElementKind::Point:
            this->Verts += n;
            break;
        }
      });
    if (this->Triangles + this->Lines + this->Verts == 0)
    {
      return nullptr;
    }
    this->reservePoints(std::min(this->Corners, this->Data.numberOfPositions()));
    this->TriangleCells.allocate(this->Triangles, 3 * this->Triangles);
    this->LineCells.allocate(this->Lines, this->LineIds);
    this->VertCells.allocate(this->Verts, this->Verts);
    this->CellPart->SetName(partArrayName);
    setNumberOfValues(this->CellPart.Get(), this->Verts + this->Lines + this->Triangles);
    std::int32_t* vertPart = this->CellPart->GetPointer(0);
    std::int32_t* linePart = vertPart + this->Verts;
    std::int32_t* trianglePart = linePart + this->Lines;

    std::vector<std::int32_t> ids;
    std::vector<std::array<float, 3>> polygon;
    std::vector<std::uint32_t> triangles;
    this->forEachElement(material,
      [&](size_t element, std::uint32_t begin, std::uint32_t end, ElementKind kind, std::int32_t part)
      {
        const std::uint32_t smoothing = this->Smoothing;
        ids.clear();
        for (std::uint32_t c = begin; c < end; ++c)
        {
          ids.push_back(this->point(c, normalKey(this->Data.corners[c], kind, smoothing, element)));
        }
        if (kind == ElementKind::Point)
        {
          for (std::int32_t id : ids)
          {
            this->VertCells.add(id);
            this->VertCells.endCell();
            *vertPart++ = part;
          }
        }
        else if (kind == ElementKind::Line)
        {
          for (std::int32_t id : ids)
          {
            this->LineCells.add(id);
          }
          this->LineCells.endCell();
          *linePart++ = part;
        }
        else if (ids.size() == 3)
        {
          this->triangle(ids[0], ids[1], ids[2]);
          *trianglePart++ = part;
        }
        else
        {
          polygon.clear();
          for (std::uint32_t c = begin; c < end; ++c)
          {
            const float* p = &this->Data.positions[3 * size_t(this->Data.corners[c].position)];
            polygon.push_back({ p[0], p[1], p[2] });
          }
          triangles.clear();
          this->Fanned += triangulatePolygon(polygon, triangles) ? 0 : 1;
          for (size_t t = 0; t < triangles.size(); t += 3)
          {
            this->triangle(ids[triangles[t]], ids[triangles[t + 1]], ids[triangles[t + 2]]);
            *trianglePart++ = part;
          }
        }
      });
    return this->polyData();
  }

  vtkSmartPointer<vtkPolyData> pointCloud()
  {
    const auto n = static_cast<std::int32_t>(this->Data.numberOfPositions());
    this->reservePoints(static_cast<size_t>(n));
    this->Verts = n;
    this->VertCells.allocate(n, n);
    this->CellPart->SetName(partArrayName);
    this->CellPart->SetNumberOfValues(n);
    this->CellPart->FillValue(0);
    for (std::int32_t v = 0; v < n; ++v)
    {
      this->PointCorner.push_back(-1 - v); // no corner: the position itself
      this->PointTexcoord.push_back(-1);
      this->PointNormalKey.push_back(noNormal);
      this->VertCells.add(v);
      this->VertCells.endCell();
    }
    return this->polyData();
  }

private:
  /// Room for the points a mesh will likely have (at most one per corner): untouched
  /// room costs no memory, and growing them copied them (memmove in the profile).
  void reservePoints(size_t points)
  {
    this->NextPoint.reserve(points);
    this->PointCorner.reserve(points);
    this->PointTexcoord.reserve(points);
    this->PointNormalKey.reserve(points);
  }

  template <typename Visit>
  void forEachElement(std::int32_t material, Visit visit)
  {
    const std::vector<Run>& runs = this->Data.runs;
    for (size_t r = 0; r < runs.size(); ++r)
    {
      if (runs[r].material != material)
      {
        continue;
      }
      this->Smoothing = runs[r].smoothing;
      const size_t last = r + 1 < runs.size() ? runs[r + 1].firstElement : this->Data.elementEnd.size();
      for (size_t e = runs[r].firstElement; e < last; ++e)
      {
        visit(e, this->Data.elementBegin(e), this->Data.elementEnd[e], this->Data.elementKind[e], runs[r].part);
      }
    }
  }

  /// The point of this corner, made when no earlier corner had the same attributes.
  std::int32_t point(std::uint32_t cornerIndex, std::int64_t normal)
  {
    const Corner& corner = this->Data.corners[cornerIndex];
    std::int32_t& first = this->FirstPoint[corner.position];
    for (std::int32_t p = first; p >= 0; p = this->NextPoint[p])
    {
      if (this->PointTexcoord[p] == corner.texcoord && this->PointNormalKey[p] == normal)
      {
        return p;
      }
    }
    const auto id = static_cast<std::int32_t>(this->PointCorner.size());
    this->PointCorner.push_back(static_cast<std::int32_t>(cornerIndex));
    this->PointTexcoord.push_back(corner.texcoord);
    this->PointNormalKey.push_back(normal);
    this->NextPoint.push_back(first);
    first = id;
    return id;
  }

  void triangle(std::int32_t a, std::int32_t b, std::int32_t c)
  {
    this->TriangleCells.add(a);
    this->TriangleCells.add(b);
    this->TriangleCells.add(c);
    this->TriangleCells.endCell();
  }

  std::int32_t position(std::int32_t point) const
  {
    const std::int32_t corner = this->PointCorner[point];
    return corner < 0 ? -1 - corner : this->Data.corners[corner].position;
  }

  vtkSmartPointer<vtkPolyData> polyData()
  {
    const auto n = static_cast<vtkIdType>(this->PointCorner.size());
    bool anyTexcoord = false;
    bool anyNormal = false;
    for (vtkIdType p = 0; p < n; ++p)
    {
      anyTexcoord = anyTexcoord || this->PointTexcoord[p] >= 0;
      anyNormal = anyNormal || this->PointNormalKey[p] != noNormal;
    }
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkFloatArray> coordinates;
    coordinates->SetNumberOfComponents(3);
    setNumberOfValues(coordinates.Get(), 3 * n);
    float* xyz = coordinates->GetPointer(0);
    for (vtkIdType p = 0; p < n; ++p)
    {
      const float* from = &this->Data.positions[3 * size_t(this->position(p))];
      std::copy(from, from + 3, xyz + 3 * p);
    }
    vtkNew<vtkPoints> points;
    points->SetData(coordinates);
    mesh->SetPoints(points);
    if (anyTexcoord)
    {
      mesh->GetPointData()->SetTCoords(this->texcoords());
    }
    if (anyNormal)
    {
      mesh->GetPointData()->SetNormals(this->normals(xyz));
    }
    if (!this->Data.colours.empty())
    {
      mesh->GetPointData()->SetScalars(this->colours());
    }
    if (this->Verts > 0)
    {
      mesh->SetVerts(this->VertCells.cells());
    }
    if (this->Lines > 0)
    {
      mesh->SetLines(this->LineCells.cells());
    }
    if (this->Triangles > 0)
    {
      mesh->SetPolys(this->TriangleCells.cells());
    }
    mesh->GetCellData()->AddArray(this->CellPart);
    return mesh;
  }

  vtkSmartPointer<vtkFloatArray> texcoords() const
  {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName(texcoordArrayName);
    array->SetNumberOfComponents(2);
    setNumberOfValues(array.Get(), 2 * static_cast<vtkIdType>(this->PointTexcoord.size()));
    float* uv = array->GetPointer(0);
    for (const std::int32_t t : this->PointTexcoord)
    {
      *uv++ = t >= 0 ? this->Data.texcoords[2 * size_t(t)] : 0.0f;
      *uv++ = t >= 0 ? this->Data.texcoords[2 * size_t(t) + 1] : 0.0f;
    }
    return array;
  }

  /// File normals where given; elsewhere the area-weighted sum of the faces' normals
  /// over the faces that share the point (its smoothing group, or its one flat face).
  vtkSmartPointer<vtkFloatArray> normals(const float* xyz) const
  {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName("Normals");
    array->SetNumberOfComponents(3);
    const auto n = static_cast<vtkIdType>(this->PointNormalKey.size());
    setNumberOfValues(array.Get(), 3 * n);
    float* out = array->GetPointer(0);
    std::fill(out, out + 3 * n, 0.0f);
    const std::int32_t* id = this->TriangleCells.connectivity->GetPointer(0);
    for (vtkIdType t = 0; t < this->Triangles; ++t, id += 3)
    {
      const float* a = xyz + 3 * id[0];
      const float* b = xyz + 3 * id[1];
      const float* c = xyz + 3 * id[2];
      const float u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const float v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      const float face[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
      for (int k = 0; k < 3; ++k)
      {
        if (this->PointNormalKey[id[k]] < noNormal)
        {
          float* sum = out + 3 * id[k];
          sum[0] += face[0];
          sum[1] += face[1];
          sum[2] += face[2];
        }
      }
    }
    for (vtkIdType p = 0; p < n; ++p)
    {
      float* normal = out + 3 * p;
      const std::int64_t key = this->PointNormalKey[p];
      if (key >= 0)
      {
        const float* from = &this->Data.normals[3 * size_t(key)];
        std::copy(from, from + 3, normal);
      }
      else if (key < noNormal)
      {
        const float length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
        for (int k = 0; k < 3 && length > 0; ++k)
        {
          normal[k] /= length;
        }
      }
    }
    return array;
  }

  vtkSmartPointer<vtkUnsignedCharArray> colours() const
  {
    auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    array->SetName(colourArrayName);
    array->SetNumberOfComponents(3);
    setNumberOfValues(array.Get(), 3 * static_cast<vtkIdType>(this->PointCorner.size()));
    unsigned char* rgb = array->GetPointer(0);
    for (size_t p = 0; p < this->PointCorner.size(); ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        const float value = this->Data.colours[3 * size_t(this->position(static_cast<std::int32_t>(p))) + k];
        *rgb++ = static_cast<unsigned char>(std::lround(std::fmin(std::fmax(value, 0.0f), 1.0f) * 255));
      }
    }
    return array;
  }

  const ObjData& Data;
  Buffer<std::int32_t> FirstPoint;  // per position: the last point made from it
  Buffer<std::int32_t> NextPoint;   // the point made before it from its position
  Buffer<std::int32_t> PointCorner; // the corner a point copies; -1 - v for a bare position
  Buffer<std::int32_t> PointTexcoord;
  Buffer<std::int64_t> PointNormalKey;
  std::uint32_t Smoothing = 0;
  size_t Corners = 0;
  vtkIdType Triangles = 0;

public:
  size_t Fanned = 0; // large polygons that were not simple

private:
  vtkIdType Lines = 0;
  vtkIdType LineIds = 0;
  vtkIdType Verts = 0;
  CellsOut TriangleCells;
  CellsOut LineCells;
  CellsOut VertCells;
  vtkNew<vtkTypeInt32Array> CellPart;
};
}

std::vector<vtkSmartPointer<vtkPolyData>> buildMeshes(const ObjData& data, size_t& fanned)
{
  std::vector<vtkSmartPointer<vtkPolyData>> meshes(data.materialNames.size());
  std::vector<size_t> fans(meshes.size(), 0);
  const auto build = [&](vtkIdType first, vtkIdType last)
  {
    for (vtkIdType m = first; m < last; ++m)
    {
      MeshBuilder builder(data);
      meshes[m] = builder.build(static_cast<std::int32_t>(m));
      fans[m] = builder.Fanned;
    }
  };
  if (data.corners.size() < minimumCornersInParallel)
  {
    build(0, static_cast<vtkIdType>(meshes.size())); // no thread pool started for it
  }
  else
  {
    // One material per task (grain 1): their sizes differ too much to split evenly.
    vtkSMPTools::For(0, static_cast<vtkIdType>(meshes.size()), 1, build);
  }
  fanned = std::accumulate(fans.begin(), fans.end(), size_t(0));
  return meshes;
}

vtkSmartPointer<vtkPolyData> buildPointCloud(const ObjData& data)
{
  return MeshBuilder(data).pointCloud();
}
}
