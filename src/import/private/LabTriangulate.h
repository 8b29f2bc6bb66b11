// Triangulating one polygon of an OBJ face, concave ones included (ear clipping).
#ifndef LabTriangulate_h
#define LabTriangulate_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lablight::obj
{
/// Polygons of up to this many vertices are ear-clipped, in at most about n^2 steps;
/// larger ones are fanned from their first vertex, in n (exact for convex polygons,
/// which polygons that large mostly are: caps, discs, outlines of flat tiles), with a
/// warning naming the line. Ear clipping is quadratic, a 100,000-vertex one took 30 s.
constexpr size_t earClippingLimit = 4096;

/// Appends n - 2 triangles, as indices 0..n-1 into `corners` (3 <= n <= earClippingLimit
/// positions), to `triangles`. Polygons that are not simple still give n - 2 triangles.
void triangulatePolygon(const std::vector<std::array<float, 3>>& corners, std::vector<std::uint32_t>& triangles);
}

#endif
