#include "LabPolygonDelaunay.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <queue>
#include <utility>

namespace lablight::obj
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
struct FaceInfo
{
  int depth = -1; // how many of the polygon's edges lie between the face and the outside
};
using FaceBase =
  CGAL::Constrained_triangulation_face_base_2<Kernel, CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>>;
using Structure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Crossing edges throw rather than get a new vertex the mesh could not name.
using Triangulation = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Structure, CGAL::No_constraint_intersection_tag>;

/// Each face's depth, outward in: faces reached without crossing one of the polygon's edges
/// share a depth; crossing one adds 1 (CGAL's polygon_triangulation example, breadth first).
void markDepths(Triangulation& cdt)
{
  std::queue<std::pair<Triangulation::Face_handle, int>> next;
  next.emplace(cdt.infinite_face(), 0);
  while (!next.empty())
  {
    std::queue<Triangulation::Face_handle> same;
    const int depth = next.front().second;
    same.push(next.front().first);
    next.pop();
    while (!same.empty())
    {
      const Triangulation::Face_handle face = same.front();
      same.pop();
      if (face->info().depth != -1)
      {
        continue;
      }
      face->info().depth = depth;
      for (int i = 0; i < 3; ++i)
      {
        const Triangulation::Face_handle neighbour = face->neighbor(i);
        if (neighbour->info().depth == -1)
        {
          if (cdt.is_constrained({ face, i }))
          {
            next.emplace(neighbour, depth + 1);
          }
          else
          {
            same.push(neighbour);
          }
        }
      }
    }
  }
}
}

bool delaunayTriangles(const std::vector<std::array<double, 2>>& ring, std::vector<std::uint32_t>& triangles)
{
  const auto n = static_cast<std::uint32_t>(ring.size());
  std::vector<std::pair<Kernel::Point_2, std::uint32_t>> corners;
  corners.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i)
  {
    corners.emplace_back(Kernel::Point_2(ring[i][0], ring[i][1]), i);
  }
  Triangulation cdt;
  cdt.insert(corners.begin(), corners.end()); // spatially sorted: n log n
  if (cdt.number_of_vertices() != n)
  {
    return false; // a corner repeated
  }
  std::vector<Triangulation::Vertex_handle> vertex(n);
  for (Triangulation::Vertex_handle v : cdt.finite_vertex_handles())
  {
    vertex[v->info()] = v;
  }
  try
  {
    for (std::uint32_t i = 0; i < n; ++i)
    {
      cdt.insert_constraint(vertex[i], vertex[(i + 1) % n]);
    }
  }
  catch (const Triangulation::Intersection_of_constraints_exception&)
  {
    return false;
  }
  markDepths(cdt);
  const size_t first = triangles.size();
  for (Triangulation::Face_handle face : cdt.finite_face_handles())
  {
    if (face->info().depth % 2 == 1)
    {
      triangles.insert(triangles.end(), { face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info() });
    }
  }
  if (triangles.size() - first != 3 * (size_t(n) - 2))
  {
    triangles.resize(first); // an edge through another corner: not simple
    return false;
  }
  return true;
}
}
