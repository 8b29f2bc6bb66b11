// Where each shadowed light's maps look from (LearnOpenGL's "Shadow Mapping" and "Point
// Shadows"): one orthographic map fitted to the scene's bounds for a directional light, one
// perspective map over the outer cone for a spot light, six 90-degree faces for a point
// light, all tiles of one depth atlas. Plain numbers, so that tests check them without GL.
#ifndef LabShadowFrusta_h
#define LabShadowFrusta_h

#include "LabLightParameters.h"

#include <array>
#include <vector>

namespace lablight
{
/// Row-major 4x4, as vtkMatrix4x4.
using Matrix = std::array<double, 16>;

Matrix multiply(const Matrix& a, const Matrix& b);

/// One view of a light into its tile of the atlas.
struct ShadowView
{
  Vec3 eye, focal, up;          // the light camera (vtkCamera's terms)
  Matrix view{};                // world to the light's eye space
  Matrix projection{};          // the light's eye space to clip space
  bool parallel = false;        // orthographic (a directional light)
  double nearZ = 0, farZ = 0;   // its clipping range
  std::array<int, 3> tile{};    // x, y and side of its tile in the atlas, texels
};

/// A light's map: one view, or six for a point light (+x, -x, +y, -y, +z, -z in world axes).
struct ShadowMap
{
  LightParameters::Type type = LightParameters::Type::Directional;
  std::vector<ShadowView> views;
  /// A texel's width on a surface facing the light: world units (parallel), or world units
  /// at unit distance from the light (perspective), for the bias.
  double texel = 0;
};

/// The maps of the shadowed lights (world space) for a scene within `bounds`: each
/// directional and spot map `resolution` texels a side, a point light's faces half that, each
/// view widened by `margin` texels so that a filter kernel near its edge reads the scene.
/// The atlas that holds them is atlasSize texels (at most maxSide a side: larger
/// resolutions are halved until it fits).
struct ShadowLayout
{
  std::vector<ShadowMap> maps;
  std::array<int, 2> atlasSize{};
  int resolution = 0; // after any halving
};
ShadowLayout layShadowMaps(const std::vector<LightParameters>& lights, const std::array<double, 6>& bounds,
  int resolution, int margin, int maxSide);

/// World to the atlas: x and y in the view's tile (atlas coordinates 0 to 1), z the depth
/// the map holds (0 to 1), after the division by w.
Matrix atlasMatrix(const ShadowView& view, const std::array<int, 2>& atlasSize);
}

#endif
