// The screen's tiles and the point lights that can reach each, built on the CPU when the lights
// or the view change, and read by the lab's shader from textures (vtkLabLightGrid).
#ifndef LabTileGrid_h
#define LabTileGrid_h

#include "LabLightCulling.h"
#include "LabLightParameters.h"

#include <array>
#include <vector>

namespace lablight
{
/// LABLIGHT_LIGHT_CULLING: "tiles" (unset: the default), "cut" (each light cut at its radius
/// but listed in every tile: the tiles' lists must change nothing against it), "off" (every
/// light everywhere: the contract itself).
enum class CullingMode
{
  Tiles,
  Cut,
  Off,
};
CullingMode cullingModeFromEnvironment();

constexpr int tileSize = 16;                // pixels a side, unless the lists would overflow maxIndices
constexpr int indexRow = 1024;              // the index texture's width
constexpr int maxIndices = indexRow * 8192; // 8192 rows: within what Mesa and GPUs allow
constexpr int texelsPerLight = 3;           // position and radius; colour and ambient; Kc, Kl, Kq and specular

struct TileGrid
{
  int tileSize = lablight::tileSize; // doubled until every light in every tile fits maxIndices
  int tilesX = 1;
  int tilesY = 1;
  std::vector<float> lights;  // texelsPerLight RGBA texels a light, a row each
  std::vector<float> tiles;   // per tile, rows from the bottom: the first index and the count
  std::vector<float> indices; // the tiles' lists one after another, indexRow a row
};

/// The lights' texels: eye-space position and culling radius (1e30: never cut), colour and
/// ambient strength, attenuation and specular strength.
std::vector<float> pointLightTexels(
  const std::vector<LightParameters>& points, const CullingBound& bound, CullingMode mode);

/// Each light's culling sphere, from `lights` (pointLightTexels), as a screen rectangle through
/// `projection` (eye to clip, row-major), appended to the lists of the tiles it covers; a
/// sphere reaching behind the eye covers them all.
TileGrid buildTileGrid(
  std::vector<float> lights, const std::array<double, 16>& projection, int width, int height, CullingMode mode);
}

#endif
