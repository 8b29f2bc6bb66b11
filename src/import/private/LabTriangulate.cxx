#include "LabTriangulate.h"

#include "LabPolygonDelaunay.h"

#include <algorithm>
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

bool triangulatePolygon(const std::vector<std::array<float, 3>>& corners, std::vector<std::uint32_t>& triangles)
{
  const std::vector<Point2> points = projected(corners);
  const auto n = static_cast<std::uint32_t>(points.size());
  if (n > earClippingLimit)
  {
    std::vector<std::array<double, 2>> ring(n);
    std::transform(points.begin(), points.end(), ring.begin(), [](const Point2& p) { return std::array{ p.x, p.y }; });
    if (delaunayTriangles(ring, triangles))
    {
      return true;
    }
    for (std::uint32_t t = 1; t + 1 < n; ++t)
    {
      triangles.insert(triangles.end(), { 0, t, t + 1 });
    }
    return false;
  }
  // The vertices left, as a ring; only those that do not turn left can lie inside an
  // ear of a simple polygon, so only they are tested (a convex polygon tests none).
  std::vector<std::uint32_t> before(n);
  std::vector<std::uint32_t> after(n);
  for (std::uint32_t i = 0; i < n; ++i)
  {
    before[i] = (i + n - 1) % n;
    after[i] = (i + 1) % n;
  }
  const auto turnsLeft = [&](std::uint32_t b) { return cross(points[before[b]], points[b], points[after[b]]) > 0; };
  std::vector<std::uint32_t> notConvex;
  std::vector<std::uint8_t> listed(n, 0);
  std::vector<std::uint8_t> gone(n, 0);
  const auto listIfNotConvex = [&](std::uint32_t i)
  {
    if (!listed[i] && !turnsLeft(i))
    {
      notConvex.push_back(i);
      listed[i] = 1;
    }
  };
  for (std::uint32_t i = 0; i < n; ++i)
  {
    listIfNotConvex(i);
  }
  // Past this many tests of a vertex inside an ear (self-crossing polygons can take n^3),
  // the rest is a fan; simple ones take fewer (4096-point stars and spirals: 0.5 n^2).
  size_t budget = 2 * size_t(n) * n + 1024;
  std::uint32_t b = 0;
  size_t left = n;
  size_t tried = 0; // ears tried since the last one clipped
  while (left > 3)
  {
    const std::uint32_t a = before[b];
    const std::uint32_t c = after[b];
    bool ear = budget > 0 && turnsLeft(b);
    size_t k = 0;
    for (; ear && k < notConvex.size(); ++k)
    {
      const std::uint32_t p = notConvex[k];
      ear = gone[p] || p == a || p == b || p == c || !inside(points[p], points[a], points[b], points[c]);
    }
    budget -= std::min(budget, k);
    // A polygon with no ear left (degenerate, self-crossing) is finished as a fan.
    if (ear || tried >= left || budget == 0)
    {
      triangles.insert(triangles.end(), { a, b, c });
      gone[b] = 1;
      after[a] = c;
      before[c] = a;
      --left;
      tried = 0;
      listIfNotConvex(a); // a vertex once listed stays listed: testing it is harmless
      listIfNotConvex(c);
      b = c;
    }
    else
    {
      b = c;
      ++tried;
    }
  }
  const std::uint32_t first = std::min({ before[b], b, after[b] }); // as the vertices were numbered
  triangles.insert(triangles.end(), { first, after[first], after[after[first]] });
  return true;
}
}
