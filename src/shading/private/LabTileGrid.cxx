#include "LabTileGrid.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <string>

namespace lablight
{
namespace
{
using Point = std::array<double, 3>;

// The square of the distance from p to the segment ab.
double segmentDistance2(const Point& p, const Point& a, const Point& b)
{
  double ab = 0, ap = 0;
  for (int i = 0; i < 3; ++i)
  {
    ab += (b[i] - a[i]) * (b[i] - a[i]);
    ap += (p[i] - a[i]) * (b[i] - a[i]);
  }
  const double t = ab > 0 ? std::clamp(ap / ab, 0.0, 1.0) : 0.0;
  double d2 = 0;
  for (int i = 0; i < 3; ++i)
  {
    const double e = p[i] - a[i] - t * (b[i] - a[i]);
    d2 += e * e;
  }
  return d2;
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

struct Slicing
{
  int slices = 1;
  double scale = 0, bias = 0; // slice = floor(log(depth) * scale + bias), as the shader finds it
  double near = 0, far = 0;
  double margin = 0; // in slices: what the shader's float log may be off by, and more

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

// A cell of the view (a tile's column, or a cluster) as the segment of its tile's middle ray
// through its depths, and how far from that segment its corners, and so all of it, reach: a
// light is at least the distance to the segment less that far from any point of it.
struct Cell
{
  Point a, b;
  double reach = 0;

  double distance(const Vec3& p) const
  {
    return std::max(0.0, std::sqrt(segmentDistance2({ p[0], p[1], p[2] }, a, b)) - reach);
  }
};

// Tile (x, y) of `tile` pixels between the eye depths `depth`.
Cell cellAt(
  const std::array<double, 16>& m, int tile, int width, int height, int x, int y, const std::array<double, 2>& depth)
{
  // The tile in NDC, a pixel wider each side for the shader's float arithmetic.
  const auto ndc = [](double pixel, int pixels) { return 2.0 * pixel / pixels - 1.0; };
  const double x0 = ndc(x * tile - 1.0, width), x1 = ndc((x + 1) * tile + 1.0, width);
  const double y0 = ndc(y * tile - 1.0, height), y1 = ndc((y + 1) * tile + 1.0, height);
  Cell cell;
  cell.a = unproject(m, (x0 + x1) / 2, (y0 + y1) / 2, depth[0]);
  cell.b = unproject(m, (x0 + x1) / 2, (y0 + y1) / 2, depth[1]);
  for (int corner = 0; corner < 8; ++corner)
  {
    const Point p = unproject(m, corner & 1 ? x1 : x0, corner & 2 ? y1 : y0, depth[corner & 4 ? 1 : 0]);
    cell.reach = std::max(cell.reach, std::sqrt(segmentDistance2(p, cell.a, cell.b)));
  }
  return cell;
}

struct Candidate
{
  double most; // maxContribution at the light's least distance to the cell
  int light;
};

// Leaves out the faintest candidates while what is left out stays under `budget`: moves them
// to the front; returns the first kept one and what was left out. A selection, halving the
// range each time, in place of a sort.
std::pair<std::vector<Candidate>::iterator, double> leaveOutFaintest(std::vector<Candidate>& candidates, double budget)
{
  auto first = candidates.begin(), last = candidates.end();
  double amount = 0;
  while (first != last)
  {
    const auto middle = first + (last - first) / 2;
    std::nth_element(first, middle, last, [](const Candidate& a, const Candidate& b) { return a.most < b.most; });
    double lower = middle->most;
    for (auto c = first; c != middle; ++c)
    {
      lower += c->most;
    }
    if (amount + lower < budget)
    {
      amount += lower; // the middle one and all fainter are left out
      first = middle + 1;
    }
    else
    {
      last = middle; // the middle one and all brighter are kept
    }
  }
  return { first, amount };
}

// What buildTileGrid shares among the tiles.
struct Culling
{
  const std::vector<LightParameters>& points;
  const CullingBound& bound;
  const std::array<double, 16>& projection;
  int width, height;
  Slicing slicing;
  double threshold = 0;      // the whole bound
  std::vector<int> fading;   // the lights that fade
  std::vector<int> steady;   // the others (with culling off, every light): listed everywhere
  std::vector<double> peaks; // each light's peakContribution
};

double most(const Culling& c, int light, double d)
{
  const Attenuation& k = c.points[light].attenuation;
  return c.peaks[light] / (k.constant + k.linear * d + k.quadratic * d * d);
}

// One row of tiles' clusters: per cluster (x fastest, then the slice) its first index into
// `indices` and its count.
struct Row
{
  std::vector<float> clusters;
  std::vector<float> indices;
};

// Row y of `grid`'s tiles. Each tile's column leaves out its faintest lights with half the
// bound; each of its clusters leaves out its own faintest of the others with what that half left.
Row fillRow(const TileGrid& grid, const Culling& c, int y, std::atomic<size_t>& total)
{
  Row row;
  row.clusters.assign(2 * size_t(grid.tilesX) * grid.slices, 0.0f);
  const std::array<double, 2> column{ c.slicing.depths(0)[0], c.slicing.depths(grid.slices - 1)[1] };
  std::vector<Candidate> reaching, candidates;
  std::vector<int> list, last;
  size_t first = 0; // of the last list
  for (int x = 0; x < grid.tilesX; ++x)
  {
    const Cell whole = cellAt(c.projection, grid.tileSize, c.width, c.height, x, y, column);
    reaching.clear();
    for (int light : c.fading)
    {
      reaching.push_back({ most(c, light, whole.distance(c.points[light].position)), light });
    }
    const auto [firstReaching, leftOut] = leaveOutFaintest(reaching, c.threshold / 2);
    for (int s = 0; s < grid.slices; ++s)
    {
      const Cell cluster = cellAt(c.projection, grid.tileSize, c.width, c.height, x, y, c.slicing.depths(s));
      candidates.clear();
      for (auto r = firstReaching; r != reaching.end(); ++r)
      {
        candidates.push_back({ most(c, r->light, cluster.distance(c.points[r->light].position)), r->light });
      }
      const auto kept = leaveOutFaintest(candidates, c.threshold - leftOut).first;
      list = c.steady;
      std::transform(kept, candidates.end(), std::back_inserter(list), [](const Candidate& k) { return k.light; });
      std::sort(list.begin(), list.end()); // in the lights' order, as unculled
      // A list like the last one is shared: fewer indices, and fragments read the same ones.
      if (list != last)
      {
        first = row.indices.size();
        row.indices.insert(row.indices.end(), list.begin(), list.end());
        last = list;
        if ((total += list.size()) > size_t(maxIndices))
        {
          return row; // too many: the grid gets larger tiles
        }
      }
      const size_t at = 2 * (size_t(s) * grid.tilesX + x);
      row.clusters[at] = float(first);
      row.clusters[at + 1] = float(list.size());
    }
  }
  return row;
}

// The grid of `tile`-pixel tiles, its rows on vtkSMPTools' threads; false where its lists
// would not fit maxIndices.
bool fill(TileGrid& grid, const Culling& c, int tile)
{
  const auto tiles = [](int pixels, int tile) { return std::max(1, (pixels + tile - 1) / tile); };
  grid.tileSize = tile;
  grid.tilesX = tiles(c.width, tile);
  grid.tilesY = tiles(c.height, tile);
  grid.slices = c.slicing.slices;
  const double clusters = double(grid.tilesX) * grid.tilesY * grid.slices;
  if (grid.tilesY * grid.slices > 8192 || clusters * double(c.steady.size()) > maxIndices)
  {
    return false;
  }
  std::vector<Row> rows(grid.tilesY);
  std::atomic<size_t> total{ 0 };
  vtkSMPTools::For(0, grid.tilesY, 1,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType y = first; y < last && total <= size_t(maxIndices); ++y)
      {
        rows[y] = fillRow(grid, c, int(y), total);
      }
    });
  if (total > size_t(maxIndices))
  {
    return false;
  }
  grid.tiles.assign(2 * size_t(grid.tilesX) * grid.tilesY * grid.slices, 0.0f);
  grid.indices.clear();
  grid.indices.reserve(total);
  for (int y = 0; y < grid.tilesY; ++y)
  {
    for (int s = 0; s < grid.slices; ++s)
    {
      for (int x = 0; x < grid.tilesX; ++x)
      {
        const size_t from = 2 * (size_t(s) * grid.tilesX + x),
                     to = 2 * ((size_t(s) * grid.tilesY + y) * grid.tilesX + x);
        grid.tiles[to] = float(grid.indices.size()) + rows[y].clusters[from];
        grid.tiles[to + 1] = rows[y].clusters[from + 1];
      }
    }
    grid.indices.insert(grid.indices.end(), rows[y].indices.begin(), rows[y].indices.end());
    rows[y] = {};
  }
  // Whole rows, and one texel where no cluster lists a light.
  grid.indices.resize(std::max<size_t>(1, (grid.indices.size() + indexRow - 1) / indexRow) * indexRow);
  return true;
}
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
      { float(p[0]), float(p[1]), float(p[2]), float(light.shadowMap), float(c[0]), float(c[1]), float(c[2]), float(light.ambient),
        float(k.constant), float(k.linear), float(k.quadratic), float(light.specular) });
  }
  return texels;
}

TileGrid buildTileGrid(const std::vector<LightParameters>& points, const CullingBound& bound,
  const std::array<double, 16>& projection, int width, int height, CullingMode mode)
{
  Culling c{ points, bound, projection, width, height, {}, 0, {}, {}, {} };
  TileGrid grid;
  grid.lights = pointLightTexels(points);
  for (int i = 0; i < int(points.size()); ++i)
  {
    const Attenuation& k = points[i].attenuation;
    (mode == CullingMode::Tiles && (k.linear > 0 || k.quadratic > 0) ? c.fading : c.steady).push_back(i);
    c.peaks.push_back(peakContribution(points[i], bound));
  }
  c.threshold = cullingThreshold(bound);
  if (!c.fading.empty())
  {
    c.slicing = slicing(projection);
    grid.sliceScale = float(c.slicing.scale);
    grid.sliceBias = float(c.slicing.bias);
  }
  // Off, or nothing that fades: one cluster listing every light.
  int tile = c.fading.empty() ? std::max({ width, height, 1 }) : tileSize;
  while (!fill(grid, c, tile))
  {
    tile *= 2; // huge images under many lights: larger tiles
  }
  double listed = 0;
  for (size_t i = 1; i < grid.tiles.size(); i += 2)
  {
    listed += grid.tiles[i];
  }
  if (!c.fading.empty() && listed > 0.9 * double(points.size()) * double(grid.tiles.size() / 2))
  {
    // The clusters keep nearly every light: one list of them all, which every fragment reads,
    // draws faster on llvmpipe (and is the contract itself).
    return buildTileGrid(points, bound, projection, width, height, CullingMode::Off);
  }
  return grid;
}
}
