// The view cut into clusters (16-pixel tiles, each sliced in depth) and the point lights each
// must draw, built on the CPU when the lights or the view change, and read by the lab's
// shader from textures (vtkLabLightGrid).
#ifndef LabTileGrid_h
#define LabTileGrid_h

#include "LabLightCulling.h"
#include "LabLightParameters.h"

#include <array>
#include <vector>

namespace lablight
{
/// LABLIGHT_LIGHT_CULLING: "tiles" (unset: the default) or "off" (every light everywhere: the
/// contract itself).
enum class CullingMode
{
  Tiles,
  Off,
};
CullingMode cullingModeFromEnvironment();

constexpr int tileSize = 16;                // pixels a side, unless the lists would overflow maxIndices
constexpr int depthSlices = 16;             // per tile, between the near and far planes
constexpr int indexRow = 1024;              // the index texture's width
constexpr int maxIndices = indexRow * 8192; // 8192 rows: within what Mesa and GPUs allow
constexpr int texelsPerLight = 3;           // position, shadow map; colour, ambient; Kc, Kl, Kq, specular

struct TileGrid
{
  int tileSize = lablight::tileSize; // doubled until every light in every cluster fits maxIndices
  int tilesX = 1;
  int tilesY = 1;
  int slices = 1;
  // A fragment at eye depth z > 0 is in slice floor(log(z) * sliceScale + sliceBias), clamped.
  float sliceScale = 0;
  float sliceBias = 0;
  std::vector<float> lights;  // texelsPerLight RGBA texels a light, a row each
  std::vector<float> tiles;   // per cluster, rows y + tilesY * slice from the bottom: first index, count
  std::vector<float> indices; // the clusters' lists one after another, indexRow a row
};

/// The lights' texels: eye-space position, colour and ambient strength, attenuation and
/// specular strength.
std::vector<float> pointLightTexels(const std::vector<LightParameters>& points);

/// The eye-space `points` for `projection` (eye to clip, row-major) and the image size. Each
/// cluster lists every light except the faintest ones there: those whose most (maxContribution
/// at the light's least distance to the cluster) adds up, over all it leaves out, to under
/// cullingThreshold.
TileGrid buildTileGrid(const std::vector<LightParameters>& points, const CullingBound& bound,
  const std::array<double, 16>& projection, int width, int height, CullingMode mode);
}

#endif
