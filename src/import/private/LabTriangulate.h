// Triangulating one polygon of an OBJ face, concave ones included (ear clipping).
#ifndef LabTriangulate_h
#define LabTriangulate_h

#include <array>
#include <cstdint>
#include <vector>

namespace lablight::obj
{
/// Appends n - 2 triangles, as indices 0..n-1 into `corners` (n >= 3 positions), to
/// `triangles`. Polygons that are not simple still give n - 2 triangles.
void triangulatePolygon(const std::vector<std::array<float, 3>>& corners, std::vector<std::uint32_t>& triangles);
}

#endif
