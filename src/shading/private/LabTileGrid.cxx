#include "LabTileGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace lablight
{
namespace
{
struct TileRect
{
  int x0, y0, x1, y1; // inclusive; x0 > x1: none
};

enum class Reach
{
  None,    // wholly behind the eye
  All,     // around the eye or across its plane: its projection is unbounded
  Bounded, // within lo..hi in NDC
};

// A plain perspective (VTK's camera without shear): clip w = -z.
bool perspective(const std::array<double, 16>& m)
{
  return m[12] == 0 && m[13] == 0 && m[14] == -1 && m[15] == 0 && m[1] == 0 && m[4] == 0 && m[0] > 0 && m[5] > 0;
}

// The sphere's exact extent on each axis: the lines from the eye tangent to it, in the plane
// of that axis and the view direction.
Reach sphereBounds(const double c[3], double r, const std::array<double, 16>& m, double lo[2], double hi[2])
{
  if (c[2] >= r)
  {
    return Reach::None;
  }
  const double scale[2] = { m[0], m[5] };
  const double shift[2] = { m[2], m[6] };
  for (int axis = 0; axis < 2; ++axis)
  {
    const double length = std::hypot(c[axis], c[2]);
    if (length <= r)
    {
      return Reach::All;
    }
    const double centre = std::atan2(c[axis], -c[2]);
    const double half = std::asin(r / length);
    if (centre + half >= M_PI / 2 || centre - half <= -M_PI / 2)
    {
      return Reach::All;
    }
    lo[axis] = scale[axis] * std::tan(centre - half) - shift[axis];
    hi[axis] = scale[axis] * std::tan(centre + half) - shift[axis];
  }
  return Reach::Bounded;
}

// Other projections (parallel ones): the sphere's bounding box, projected.
Reach boxBounds(const double c[3], double r, const std::array<double, 16>& m, double lo[2], double hi[2])
{
  lo[0] = lo[1] = 1e300;
  hi[0] = hi[1] = -1e300;
  int behind = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[3] = { c[0] + (corner & 1 ? r : -r), c[1] + (corner & 2 ? r : -r), c[2] + (corner & 4 ? r : -r) };
    double clip[4];
    for (int row = 0; row < 4; ++row)
    {
      clip[row] = m[row * 4] * p[0] + m[row * 4 + 1] * p[1] + m[row * 4 + 2] * p[2] + m[row * 4 + 3];
    }
    if (clip[3] <= 1e-9)
    {
      ++behind;
      continue;
    }
    for (int axis = 0; axis < 2; ++axis)
    {
      lo[axis] = std::min(lo[axis], clip[axis] / clip[3]);
      hi[axis] = std::max(hi[axis], clip[axis] / clip[3]);
    }
  }
  return behind == 8 ? Reach::None : behind > 0 ? Reach::All : Reach::Bounded;
}

// The tiles a sphere covers once projected.
TileRect coveredTiles(const double c[3], double r, const std::array<double, 16>& m, int width, int height, int tile,
  int tilesX, int tilesY)
{
  const TileRect all{ 0, 0, tilesX - 1, tilesY - 1 };
  double lo[2], hi[2];
  const Reach reach = perspective(m) ? sphereBounds(c, r, m, lo, hi) : boxBounds(c, r, m, lo, hi);
  if (reach != Reach::Bounded)
  {
    return reach == Reach::All ? all : TileRect{ 1, 0, 0, 0 };
  }
  // NDC to tiles as the shader maps them, a pixel wider each side for its float arithmetic.
  const auto tileOf = [tile](double ndc, int pixels, double margin, int tiles)
  {
    const double t = std::floor(((ndc * 0.5 + 0.5) * pixels + margin) / tile);
    return int(std::clamp(t, -1.0, double(tiles)));
  };
  TileRect rect{ tileOf(lo[0], width, -1, tilesX), tileOf(lo[1], height, -1, tilesY), tileOf(hi[0], width, 1, tilesX),
    tileOf(hi[1], height, 1, tilesY) };
  rect.x0 = std::max(rect.x0, 0);
  rect.y0 = std::max(rect.y0, 0);
  rect.x1 = std::min(rect.x1, tilesX - 1);
  rect.y1 = std::min(rect.y1, tilesY - 1);
  return rect.x0 > rect.x1 || rect.y0 > rect.y1 ? TileRect{ 1, 0, 0, 0 } : rect;
}

using Point = std::array<double, 3>;

double distance(const Point& a, const Point& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The distance from p to the segment ab.
double segmentDistance(const Point& p, const Point& a, const Point& b)
{
  double ab = 0, ap = 0;
  for (int i = 0; i < 3; ++i)
  {
    ab += (b[i] - a[i]) * (b[i] - a[i]);
    ap += (p[i] - a[i]) * (b[i] - a[i]);
  }
  const double t = ab > 0 ? std::clamp(ap / ab, 0.0, 1.0) : 0.0;
  return distance(p, { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) });
}

// The eye depths (-z) where the projection's NDC z is -1 and 1, on the view axis.
std::array<double, 2> clipDepths(const std::array<double, 16>& m)
{
  std::array<double, 2> depths{};
  for (int i = 0; i < 2; ++i)
  {
    const double s = i == 0 ? -1.0 : 1.0;
    depths[i] = -(s * m[15] - m[11]) / (m[10] - s * m[14]);
  }
  return depths;
}

// The eye-space point at NDC (x, y) and eye depth `depth`: the projection's rows x and y
// solved for the eye's x and y.
Point unproject(const std::array<double, 16>& m, double x, double y, double depth)
{
  const double z = -depth;
  const double a11 = m[0] - x * m[12], a12 = m[1] - x * m[13], b1 = x * (m[14] * z + m[15]) - m[2] * z - m[3];
  const double a21 = m[4] - y * m[12], a22 = m[5] - y * m[13], b2 = y * (m[14] * z + m[15]) - m[6] * z - m[7];
  const double det = a11 * a22 - a12 * a21;
  return { (b1 * a22 - a12 * b2) / det, (a11 * b2 - a21 * b1) / det, z };
}

// A cluster as the segment of its tile's middle ray through its slice, and how far from that
// segment its corners, and so all of it, reach: a light is at least the distance to the
// segment less that far from any point of it.
struct Cluster
{
  Point a, b;
  double reach = 0;
};

struct Slicing
{
  int slices = 1;
  double scale = 0, bias = 0; // slice = floor(log(depth) * scale + bias), as the shader finds it
  double near = 0, far = 0;
  double margin = 0; // in slices: what the shader's float log may be off by, and more

  // The slice of `depth`, or of a depth `margin` slices either way (side -1 or 1).
  int of(double depth, int side) const
  {
    if (slices == 1)
    {
      return 0;
    }
    const double at = std::log(std::max(depth, 1e-300)) * scale + bias + side * margin;
    return int(std::clamp(std::floor(at), 0.0, slices - 1.0));
  }

  // The depths of slice s, `margin` wider each side.
  std::array<double, 2> depths(int s) const
  {
    if (slices == 1)
    {
      return { near - 0.01 * (far - near), far + 0.01 * (far - near) };
    }
    return { std::exp((s - margin - bias) / scale), std::exp((s + 1 + margin - bias) / scale) };
  }
};

// Logarithmic slices between the clipping planes (each as deep for its distance); one slice
// where the near plane is not in front of the eye.
Slicing slicing(const std::array<double, 16>& projection)
{
  const std::array<double, 2> d = clipDepths(projection);
  Slicing s;
  s.near = std::min(d[0], d[1]);
  s.far = std::max(d[0], d[1]);
  if (s.near > 0 && s.far > s.near && std::isfinite(s.far))
  {
    s.slices = depthSlices;
    s.scale = depthSlices / std::log(s.far / s.near);
    s.bias = -std::log(s.near) * s.scale;
    s.margin = 0.02 + 1e-5 * s.scale * std::max(std::abs(std::log(s.near)), std::abs(std::log(s.far)));
  }
  return s;
}

struct Candidate
{
  double most; // maxContribution at the light's least distance to the cluster
  int light;
};
}

CullingMode cullingModeFromEnvironment()
{
  const char* value = std::getenv("LABLIGHT_LIGHT_CULLING");
  return value && std::string(value) == "off" ? CullingMode::Off : CullingMode::Tiles;
}

std::vector<float> pointLightTexels(const std::vector<LightParameters>& points)
{
  std::vector<float> texels;
  for (const LightParameters& light : points)
  {
    const Vec3& p = light.position;
    const Vec3& c = light.colour;
    const Attenuation& k = light.attenuation;
    texels.insert(texels.end(),
      { float(p[0]), float(p[1]), float(p[2]), 0.0f, float(c[0]), float(c[1]), float(c[2]), float(light.ambient),
        float(k.constant), float(k.linear), float(k.quadratic), float(light.specular) });
  }
  return texels;
}

TileGrid buildTileGrid(const std::vector<LightParameters>& points, const CullingBound& bound,
  const std::array<double, 16>& projection, int width, int height, CullingMode mode)
{
  TileGrid grid;
  grid.lights = pointLightTexels(points);
  const int count = int(points.size());
  const Slicing slices = mode == CullingMode::Tiles ? slicing(projection) : Slicing{};
  if (mode == CullingMode::Off)
  {
    grid.tileSize = std::max(width, height); // one cluster listing every light
  }
  const auto tiles = [](int pixels, int tile) { return std::max(1, (pixels + tile - 1) / tile); };
  while (double(tiles(width, grid.tileSize)) * tiles(height, grid.tileSize) * slices.slices * count > maxIndices ||
    tiles(height, grid.tileSize) * slices.slices > 8192)
  {
    grid.tileSize *= 2; // huge images under many lights: larger tiles
  }
  grid.tilesX = tiles(width, grid.tileSize);
  grid.tilesY = tiles(height, grid.tileSize);
  grid.slices = slices.slices;
  grid.sliceScale = float(slices.scale);
  grid.sliceBias = float(slices.bias);
  const int tileCount = grid.tilesX * grid.tilesY;
  const size_t clusterCount = size_t(tileCount) * grid.slices;

  std::vector<Cluster> clusters(clusterCount);
  for (int s = 0; s < grid.slices; ++s)
  {
    const std::array<double, 2> depth = slices.depths(s);
    for (int ty = 0; ty < grid.tilesY; ++ty)
    {
      for (int tx = 0; tx < grid.tilesX; ++tx)
      {
        // The tile in NDC, a pixel wider each side as in coveredTiles.
        const auto ndc = [](double pixel, int pixels) { return 2.0 * pixel / pixels - 1.0; };
        const double x0 = ndc(tx * grid.tileSize - 1.0, width), x1 = ndc((tx + 1) * grid.tileSize + 1.0, width);
        const double y0 = ndc(ty * grid.tileSize - 1.0, height), y1 = ndc((ty + 1) * grid.tileSize + 1.0, height);
        Cluster& cluster = clusters[(size_t(s) * grid.tilesY + ty) * grid.tilesX + tx];
        cluster.a = unproject(projection, (x0 + x1) / 2, (y0 + y1) / 2, depth[0]);
        cluster.b = unproject(projection, (x0 + x1) / 2, (y0 + y1) / 2, depth[1]);
        for (int corner = 0; corner < 8; ++corner)
        {
          const Point p =
            unproject(projection, corner & 1 ? x1 : x0, corner & 2 ? y1 : y0, depth[corner & 4 ? 1 : 0]);
          cluster.reach = std::max(cluster.reach, segmentDistance(p, cluster.a, cluster.b));
        }
      }
    }
  }

  // Half the bound for the lights whose radius misses a cluster, at most one share each;
  // the other half, and what those leave, for the faintest of the lights that reach it.
  const double threshold = cullingThreshold({ bound.materialMax, bound.space, 1 });
  const int fading = int(std::count_if(points.begin(), points.end(),
    [](const LightParameters& l) { return l.attenuation.linear > 0 || l.attenuation.quadratic > 0; }));
  CullingBound shared = bound;
  shared.culledLights = 2 * std::max(fading, 1);
  const double share = cullingThreshold(shared);
  std::vector<std::vector<Candidate>> candidates(clusterCount);
  std::vector<int> steady; // lights that do not fade: listed everywhere
  for (int i = 0; i < count; ++i)
  {
    const LightParameters& light = points[i];
    const double r = mode == CullingMode::Off ? HUGE_VAL : cullingRadius(light, shared);
    if (!std::isfinite(r))
    {
      steady.push_back(i);
      continue;
    }
    const double c[3] = { light.position[0], light.position[1], light.position[2] };
    const TileRect rect = coveredTiles(c, r, projection, width, height, grid.tileSize, grid.tilesX, grid.tilesY);
    const int s0 = slices.of(-c[2] - r, -1), s1 = slices.of(-c[2] + r, 1);
    for (int s = s0; r > 0 && s <= s1; ++s)
    {
      for (int y = rect.y0; y <= rect.y1; ++y)
      {
        for (int x = rect.x0; x <= rect.x1; ++x)
        {
          const size_t at = (size_t(s) * grid.tilesY + y) * grid.tilesX + x;
          const Cluster& cluster = clusters[at];
          const double d = std::max(0.0, segmentDistance({ c[0], c[1], c[2] }, cluster.a, cluster.b) - cluster.reach);
          if (d < r)
          {
            candidates[at].push_back({ maxContribution(light, d, bound), i });
          }
        }
      }
    }
  }

  std::vector<int> list;
  for (std::vector<Candidate>& reaching : candidates)
  {
    const int missing = fading - int(reaching.size());
    double budget = threshold - missing * share;
    std::sort(reaching.begin(), reaching.end(), [](const Candidate& a, const Candidate& b) { return a.most < b.most; });
    list = steady;
    for (const Candidate& candidate : reaching)
    {
      if (candidate.most < budget)
      {
        budget -= candidate.most; // left out; once one is listed, all the brighter ones are
      }
      else
      {
        list.push_back(candidate.light);
      }
    }
    std::sort(list.begin(), list.end()); // in the lights' order, as unculled
    grid.tiles.push_back(float(grid.indices.size()));
    grid.tiles.push_back(float(list.size()));
    grid.indices.insert(grid.indices.end(), list.begin(), list.end());
  }
  // Whole rows, and one texel where no cluster lists a light.
  grid.indices.resize(std::max<size_t>(1, (grid.indices.size() + indexRow - 1) / indexRow) * indexRow);
  return grid;
}
}
