// Triangulating one polygon of an OBJ face, concave ones included: ear clipping for small
// ones, CGAL's constrained Delaunay triangulation for large ones.
#ifndef LabTriangulate_h
#define LabTriangulate_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lablight::obj
{
/// Polygons of up to this many vertices are ear-clipped, in at most about n^2 steps (fast
/// for small ones, and bridged holes' repeated corners are handled); larger ones get a
/// constrained Delaunay triangulation, in n log n (ear clipping took 30 s for 100,000).
constexpr size_t earClippingLimit = 4096;

/// Appends n - 2 triangles, as indices 0..n-1 into `corners` (n >= 3 positions), to
/// `triangles`. Polygons that are not simple still give n - 2 triangles: above
/// earClippingLimit a fan from the first corner, and the answer is false.
bool triangulatePolygon(const std::vector<std::array<float, 3>>& corners, std::vector<std::uint32_t>& triangles);
}

#endif
