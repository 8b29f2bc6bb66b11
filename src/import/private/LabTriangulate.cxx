#include "LabTriangulate.h"

#include <cmath>

namespace lablight::obj
{
namespace
{
struct Point2
{
  double x;
  double y;
};

double cross(const Point2& a, const Point2& b, const Point2& c)
{
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool same(const Point2& a, const Point2& b)
{
  return a.x == b.x && a.y == b.y;
}

/// Inside or on the edge of triangle abc; a copy of a corner (a polygon with a hole
/// joined by a bridge repeats two vertices) does not count.
bool inside(const Point2& p, const Point2& a, const Point2& b, const Point2& c)
{
  if (same(p, a) || same(p, b) || same(p, c))
  {
    return false;
  }
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

/// The polygon in the plane of its Newell normal, turning counter-clockwise.
std::vector<Point2> projected(const std::vector<std::array<float, 3>>& corners)
{
  double normal[3] = { 0, 0, 0 };
  const size_t n = corners.size();
  for (size_t i = 0; i < n; ++i)
  {
    const auto& a = corners[i];
    const auto& b = corners[(i + 1) % n];
    normal[0] += (double(a[1]) - b[1]) * (double(a[2]) + b[2]);
    normal[1] += (double(a[2]) - b[2]) * (double(a[0]) + b[0]);
    normal[2] += (double(a[0]) - b[0]) * (double(a[1]) + b[1]);
  }
  int axis = 2; // drop the normal's largest component
  if (std::fabs(normal[0]) > std::fabs(normal[1]) && std::fabs(normal[0]) > std::fabs(normal[2]))
  {
    axis = 0;
  }
  else if (std::fabs(normal[1]) > std::fabs(normal[2]))
  {
    axis = 1;
  }
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  const bool flip = normal[axis] < 0;
  std::vector<Point2> points(n);
  for (size_t i = 0; i < n; ++i)
  {
    points[i] = { corners[i][u], flip ? -double(corners[i][v]) : double(corners[i][v]) };
  }
  return points;
}
}

void triangulatePolygon(const std::vector<std::array<float, 3>>& corners, std::vector<std::uint32_t>& triangles)
{
  const std::vector<Point2> points = projected(corners);
  std::vector<std::uint32_t> left(points.size());
  for (size_t i = 0; i < left.size(); ++i)
  {
    left[i] = static_cast<std::uint32_t>(i);
  }
  size_t i = 0;
  size_t tried = 0; // ears tried since the last one clipped
  while (left.size() > 3)
  {
    const size_t n = left.size();
    const std::uint32_t a = left[(i + n - 1) % n];
    const std::uint32_t b = left[i % n];
    const std::uint32_t c = left[(i + 1) % n];
    bool ear = cross(points[a], points[b], points[c]) > 0;
    for (size_t k = 0; ear && k < n; ++k)
    {
      const std::uint32_t p = left[k];
      ear = p == a || p == b || p == c || !inside(points[p], points[a], points[b], points[c]);
    }
    // A polygon with no ear left (degenerate, self-crossing) is finished as a fan.
    if (ear || tried >= n)
    {
      triangles.insert(triangles.end(), { a, b, c });
      left.erase(left.begin() + static_cast<long>(i % n));
      tried = 0;
    }
    else
    {
      ++i;
      ++tried;
    }
    i %= left.size();
  }
  triangles.insert(triangles.end(), { left[0], left[1], left[2] });
}
}
