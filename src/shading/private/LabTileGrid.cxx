#include "LabTileGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace lablight
{
namespace
{
constexpr float neverCut = 1e30f;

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

// The tiles a light's culling sphere covers once projected.
TileRect coveredTiles(
  const float* place, const std::array<double, 16>& m, int width, int height, int tile, int tilesX, int tilesY)
{
  const TileRect all{ 0, 0, tilesX - 1, tilesY - 1 };
  const double r = place[3];
  if (!(r < neverCut))
  {
    return all;
  }
  const double c[3] = { place[0], place[1], place[2] };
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
}

CullingMode cullingModeFromEnvironment()
{
  const char* value = std::getenv("LABLIGHT_LIGHT_CULLING");
  const std::string mode = value ? value : "";
  return mode == "off" ? CullingMode::Off : mode == "cut" ? CullingMode::Cut : CullingMode::Tiles;
}

std::vector<float> pointLightTexels(
  const std::vector<LightParameters>& points, const CullingBound& bound, CullingMode mode)
{
  std::vector<float> texels;
  for (const LightParameters& light : points)
  {
    const double radius = mode == CullingMode::Off ? neverCut : std::min<double>(cullingRadius(light, bound), neverCut);
    const Vec3& p = light.position;
    const Vec3& c = light.colour;
    const Attenuation& k = light.attenuation;
    texels.insert(texels.end(),
      { float(p[0]), float(p[1]), float(p[2]), float(radius), float(c[0]), float(c[1]), float(c[2]),
        float(light.ambient), float(k.constant), float(k.linear), float(k.quadratic), float(light.specular) });
  }
  return texels;
}

TileGrid buildTileGrid(
  std::vector<float> lights, const std::array<double, 16>& projection, int width, int height, CullingMode mode)
{
  TileGrid grid;
  grid.lights = std::move(lights);
  const int count = int(grid.lights.size()) / (4 * texelsPerLight);
  const auto tiles = [](int pixels, int tile) { return std::max(1, (pixels + tile - 1) / tile); };
  while (double(tiles(width, grid.tileSize)) * tiles(height, grid.tileSize) * count > maxIndices)
  {
    grid.tileSize *= 2; // huge images under many lights: larger tiles
  }
  grid.tilesX = tiles(width, grid.tileSize);
  grid.tilesY = tiles(height, grid.tileSize);
  std::vector<std::vector<int>> lists(size_t(grid.tilesX) * grid.tilesY);
  for (int i = 0; i < count; ++i)
  {
    const float* place = &grid.lights[size_t(i) * 4 * texelsPerLight];
    if (!(place[3] > 0))
    {
      continue; // never reaches the threshold
    }
    const TileRect rect = mode == CullingMode::Tiles
      ? coveredTiles(place, projection, width, height, grid.tileSize, grid.tilesX, grid.tilesY)
      : TileRect{ 0, 0, grid.tilesX - 1, grid.tilesY - 1 };
    for (int y = rect.y0; y <= rect.y1; ++y)
    {
      for (int x = rect.x0; x <= rect.x1; ++x)
      {
        lists[size_t(y) * grid.tilesX + x].push_back(i);
      }
    }
  }
  for (const std::vector<int>& list : lists)
  {
    grid.tiles.push_back(float(grid.indices.size()));
    grid.tiles.push_back(float(list.size()));
    grid.indices.insert(grid.indices.end(), list.begin(), list.end());
  }
  // Whole rows, and one texel where no tile lists a light.
  grid.indices.resize(std::max<size_t>(1, (grid.indices.size() + indexRow - 1) / indexRow) * indexRow);
  return grid;
}
}
