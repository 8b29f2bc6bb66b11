// vtkLabLightGrid: a renderer's point lights and clusters (LabTileGrid.h) as float textures,
// shared by every actor the lab shades in it, through its mapper or attached.
#ifndef vtkLabLightGrid_h
#define vtkLabLightGrid_h

#include "LabColorSpace.h"
#include "LabLightRig.h"
#include "LabTileGrid.h"

#include <vtkNew.h>
#include <vtkObject.h>

#include <array>

class vtkRenderer;
class vtkTextureObject;

namespace lablight
{
/// What the lab's shader reads the grid with (setLabUniforms sets them).
struct GridUniforms
{
  int pointLights = 0; // texture units
  int tileLists = 0;
  int tileIndices = 0;
  std::array<float, 16> projection{}; // eye to clip, column-major
  std::array<float, 2> tileScale{};   // NDC's [0, 1] to tiles
  std::array<float, 3> tileCount{};   // tiles across and up, slices
  std::array<float, 2> slicing{};     // TileGrid's sliceScale and sliceBias
};
}

class vtkLabLightGrid : public vtkObject
{
public:
  static vtkLabLightGrid* New();
  vtkTypeMacro(vtkLabLightGrid, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The renderer's grid, made on first use and kept in its information.
  static vtkLabLightGrid* Of(vtkRenderer* renderer);

  /// The grid of the rig's point lights for the renderer's active camera and size, rebuilt
  /// only where those changed (or, with `keep`, only if there is none yet), its textures
  /// bound until the renderer's render ends.
  lablight::GridUniforms Prepare(
    vtkRenderer* renderer, const lablight::LightRig& rig, lablight::ColorSpace space, bool keep = false);

  /// How many times the grid of lights was built: a frame that changes nothing builds none.
  vtkGetMacro(Builds, int);

protected:
  vtkLabLightGrid();
  ~vtkLabLightGrid() override;

private:
  vtkLabLightGrid(const vtkLabLightGrid&) = delete;
  void operator=(const vtkLabLightGrid&) = delete;

  void Upload(vtkRenderer* renderer, const lablight::TileGrid& grid);
  void Deactivate();

  vtkNew<vtkTextureObject> PointLights;
  vtkNew<vtkTextureObject> TileLists;
  vtkNew<vtkTextureObject> TileIndices;
  // What the textures hold now.
  std::vector<double> Lights; // the lights and the bound
  std::array<double, 16> Projection{};
  int Width = 0;
  int Height = 0;
  lablight::CullingMode Mode = lablight::CullingMode::Tiles;
  int Builds = 0;
  lablight::GridUniforms Uniforms;
};

#endif
