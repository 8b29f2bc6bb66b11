// Triangulating a large simple polygon in n log n: CGAL's constrained Delaunay triangulation
// of its edges, keeping the triangles inside it.
#ifndef LabPolygonDelaunay_h
#define LabPolygonDelaunay_h

#include <array>
#include <cstdint>
#include <vector>

namespace lablight::obj
{
/// Appends the n - 2 triangles of the polygon `ring` (n corners in a plane, counter-clockwise),
/// counter-clockwise, as indices into `ring`; false, with nothing appended, where the polygon
/// is not simple (edges that cross, a corner repeated or on another edge).
bool delaunayTriangles(const std::vector<std::array<double, 2>>& ring, std::vector<std::uint32_t>& triangles);
}

#endif
