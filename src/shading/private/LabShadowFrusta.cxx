#include "LabShadowFrusta.h"

#include <algorithm>
#include <cmath>

namespace lablight
{
namespace
{
constexpr double pi = 3.14159265358979323846;

Vec3 sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3 cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Vec3 normalized(const Vec3& v)
{
  const double n = std::sqrt(dot(v, v));
  return n > 0 ? Vec3{ v[0] / n, v[1] / n, v[2] / n } : Vec3{ 0, 0, -1 };
}

// Any unit vector across `d`, for a light camera's view-up.
Vec3 across(const Vec3& d)
{
  return normalized(cross(d, std::abs(d[1]) < 0.9 ? Vec3{ 0, 1, 0 } : Vec3{ 1, 0, 0 }));
}

// gluLookAt's matrix, which vtkCamera's view transform is.
Matrix lookAt(const Vec3& eye, const Vec3& focal, const Vec3& up)
{
  const Vec3 f = normalized(sub(focal, eye));
  const Vec3 s = normalized(cross(f, up));
  const Vec3 u = cross(s, f);
  return { s[0], s[1], s[2], -dot(s, eye), u[0], u[1], u[2], -dot(u, eye), -f[0], -f[1], -f[2], dot(f, eye), 0, 0,
    0, 1 };
}

Matrix orthographic(double l, double r, double b, double t, double n, double f)
{
  return { 2 / (r - l), 0, 0, -(r + l) / (r - l), 0, 2 / (t - b), 0, -(t + b) / (t - b), 0, 0, -2 / (f - n),
    -(f + n) / (f - n), 0, 0, 0, 1 };
}

// A square frustum whose half-angle has the tangent `tanHalf`.
Matrix perspective(double tanHalf, double n, double f)
{
  const double c = 1 / tanHalf;
  return { c, 0, 0, 0, 0, c, 0, 0, 0, 0, (f + n) / (n - f), 2 * f * n / (n - f), 0, 0, -1, 0 };
}

Vec3 transformedPoint(const Matrix& m, const Vec3& p)
{
  Vec3 out;
  for (int r = 0; r < 3; ++r)
  {
    out[r] = m[r * 4] * p[0] + m[r * 4 + 1] * p[1] + m[r * 4 + 2] * p[2] + m[r * 4 + 3];
  }
  return out;
}

std::array<Vec3, 8> corners(const std::array<double, 6>& b)
{
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i)
  {
    c[i] = { b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)] };
  }
  return c;
}

// The distance from p to the box, 0 inside it.
double distanceToBox(const Vec3& p, const std::array<double, 6>& b)
{
  double sum = 0;
  for (int a = 0; a < 3; ++a)
  {
    const double d = std::max({ b[2 * a] - p[a], 0.0, p[a] - b[2 * a + 1] });
    sum += d * d;
  }
  return std::sqrt(sum);
}

// Near and far planes for a light at `p` that sees the whole box: the far plane past its
// farthest corner, the near one before the box (a thousandth of the far where p is inside).
std::array<double, 2> depthRange(const Vec3& p, const std::array<double, 6>& bounds)
{
  double farthest = 0;
  for (const Vec3& c : corners(bounds))
  {
    farthest = std::max(farthest, std::sqrt(dot(sub(c, p), sub(c, p))));
  }
  const double far = std::max(farthest * 1.01, 1e-6);
  return { std::max(distanceToBox(p, bounds) * 0.99, far * 1e-3), far };
}

ShadowView perspectiveView(const Vec3& eye, const Vec3& axis, const Vec3& up, double tanHalf,
  const std::array<double, 6>& bounds)
{
  ShadowView v;
  v.eye = eye;
  v.focal = { eye[0] + axis[0], eye[1] + axis[1], eye[2] + axis[2] };
  v.up = up;
  v.view = lookAt(v.eye, v.focal, v.up);
  const auto [n, f] = depthRange(eye, bounds);
  v.nearZ = n;
  v.farZ = f;
  v.projection = perspective(tanHalf, n, f);
  return v;
}

ShadowMap directionalMap(const LightParameters& light, const std::array<double, 6>& b, int side, int margin)
{
  const Vec3 d = normalized(light.direction);
  const Vec3 centre{ (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  const double radius = std::max(0.5 * std::sqrt(dot(sub({ b[1], b[3], b[5] }, { b[0], b[2], b[4] }),
                                                    sub({ b[1], b[3], b[5] }, { b[0], b[2], b[4] }))),
    1e-6);
  ShadowView v;
  v.parallel = true;
  v.eye = { centre[0] - 2 * radius * d[0], centre[1] - 2 * radius * d[1], centre[2] - 2 * radius * d[2] };
  v.focal = centre;
  v.up = across(d);
  v.view = lookAt(v.eye, v.focal, v.up);
  // The box's extent across the light, in its eye space, squared so that texels are square.
  Vec3 lo{ 1e300, 1e300, 1e300 }, hi{ -1e300, -1e300, -1e300 };
  for (const Vec3& c : corners(b))
  {
    const Vec3 e = transformedPoint(v.view, c);
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], e[a]);
      hi[a] = std::max(hi[a], e[a]);
    }
  }
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], 1e-6 }) * side / (side - 2.0 * margin);
  const double cx = (lo[0] + hi[0]) / 2, cy = (lo[1] + hi[1]) / 2;
  const double depth = std::max(hi[2] - lo[2], 1e-6);
  v.nearZ = -hi[2] - 0.01 * depth;
  v.farZ = -lo[2] + 0.01 * depth;
  v.projection = orthographic(cx - extent / 2, cx + extent / 2, cy - extent / 2, cy + extent / 2, v.nearZ, v.farZ);
  ShadowMap map;
  map.views = { v };
  map.texel = extent / side;
  return map;
}

ShadowMap spotMap(const LightParameters& light, const std::array<double, 6>& bounds, int side, int margin)
{
  const Vec3 axis = normalized(light.direction);
  const double cone = std::min(light.outerCone, 89.0) * pi / 180;
  const double tanHalf = std::tan(cone) * side / (side - 2.0 * margin);
  ShadowMap map;
  map.views = { perspectiveView(light.position, axis, across(axis), tanHalf, bounds) };
  map.texel = 2 * tanHalf / side;
  return map;
}

ShadowMap pointMap(const LightParameters& light, const std::array<double, 6>& bounds, int side, int margin)
{
  // OpenGL's cube-map faces and their up vectors.
  const std::array<std::array<Vec3, 2>, 6> faces{ { { { { 1, 0, 0 }, { 0, -1, 0 } } },
    { { { -1, 0, 0 }, { 0, -1, 0 } } }, { { { 0, 1, 0 }, { 0, 0, 1 } } }, { { { 0, -1, 0 }, { 0, 0, -1 } } },
    { { { 0, 0, 1 }, { 0, -1, 0 } } }, { { { 0, 0, -1 }, { 0, -1, 0 } } } } };
  const double tanHalf = double(side) / (side - 2.0 * margin);
  ShadowMap map;
  for (const auto& [axis, up] : faces)
  {
    map.views.push_back(perspectiveView(light.position, axis, up, tanHalf, bounds));
  }
  map.texel = 2 * tanHalf / side;
  return map;
}
}

Matrix multiply(const Matrix& a, const Matrix& b)
{
  Matrix m{};
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      for (int k = 0; k < 4; ++k)
      {
        m[r * 4 + c] += a[r * 4 + k] * b[k * 4 + c];
      }
    }
  }
  return m;
}

ShadowLayout layShadowMaps(const std::vector<LightParameters>& lights, const std::array<double, 6>& bounds,
  int resolution, int margin, int maxSide)
{
  // Directional and spot maps take a cell of the atlas each, a point light's six faces
  // (half as wide) four to a cell.
  int big = 0, small = 0;
  for (const LightParameters& light : lights)
  {
    (light.isPoint() ? small : big) += light.isPoint() ? 6 : 1;
  }
  const int cells = big + (small + 3) / 4;
  const int columns = std::max(1, int(std::ceil(std::sqrt(double(cells)))));
  const int rows = std::max(1, (cells + columns - 1) / columns);
  ShadowLayout layout;
  layout.resolution = resolution;
  while (layout.resolution > 64 && std::max(columns, rows) * layout.resolution > maxSide)
  {
    layout.resolution /= 2;
  }
  const int r = layout.resolution;
  layout.atlasSize = { columns * r, rows * r };
  // Directional and spot maps fill the first cells in order, point lights' faces the rest.
  int cell = 0, quarter = 0;
  for (const LightParameters& light : lights)
  {
    ShadowMap map = light.isPoint() ? pointMap(light, bounds, r / 2, margin)
      : light.isSpot()              ? spotMap(light, bounds, r, margin)
                                    : directionalMap(light, bounds, r, margin);
    map.type = light.type;
    for (ShadowView& view : map.views)
    {
      if (light.isPoint())
      {
        const int c = big + quarter / 4, q = quarter % 4;
        view.tile = { (c % columns) * r + (q % 2) * (r / 2), (c / columns) * r + (q / 2) * (r / 2), r / 2 };
        ++quarter;
      }
      else
      {
        view.tile = { (cell % columns) * r, (cell / columns) * r, r };
        ++cell;
      }
    }
    layout.maps.push_back(map);
  }
  return layout;
}

Matrix atlasMatrix(const ShadowView& view, const std::array<int, 2>& atlasSize)
{
  const double w = atlasSize[0], h = atlasSize[1];
  const double side = view.tile[2];
  const Matrix toTile{ side / (2 * w), 0, 0, (view.tile[0] + side / 2) / w, 0, side / (2 * h), 0,
    (view.tile[1] + side / 2) / h, 0, 0, 0.5, 0.5, 0, 0, 0, 1 };
  return multiply(toTile, multiply(view.projection, view.view));
}
}
