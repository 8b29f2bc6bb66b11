#include "vtkLabLightGrid.h"

#include "vtkLabShading.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkInformation.h>
#include <vtkInformationObjectBaseKey.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextureObject.h>

#include <algorithm>

vtkStandardNewMacro(vtkLabLightGrid);

namespace
{
// The largest Kd or Ks channel of the renderer's visible actors, at least 1 (maps are at most 1).
double materialMax(vtkRenderer* renderer)
{
  double most = 1.0;
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    vtkProperty* p = actor->GetVisibility() ? actor->GetProperty() : nullptr;
    for (int c = 0; p && c < 3; ++c)
    {
      most = std::max({ most, p->GetDiffuse() * p->GetDiffuseColor()[c], p->GetSpecular() * p->GetSpecularColor()[c] });
    }
  }
  return most;
}
}

vtkLabLightGrid::vtkLabLightGrid() = default;

vtkLabLightGrid::~vtkLabLightGrid() = default;

void vtkLabLightGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Width << " x " << this->Height << "\n";
  os << indent << "Clusters: " << this->Uniforms.tileCount[0] << " x " << this->Uniforms.tileCount[1] << " x "
     << this->Uniforms.tileCount[2] << "\n";
}

vtkLabLightGrid* vtkLabLightGrid::Of(vtkRenderer* renderer)
{
  vtkInformation* info = renderer->GetInformation();
  if (auto* grid = vtkLabLightGrid::SafeDownCast(info->Get(vtkLabShading::LIGHT_GRID())))
  {
    return grid;
  }
  vtkNew<vtkLabLightGrid> grid;
  info->Set(vtkLabShading::LIGHT_GRID(), grid);
  vtkNew<vtkCallbackCommand> end;
  end->SetClientData(grid.Get());
  end->SetCallback(
    [](vtkObject*, unsigned long, void* grid, void*) { static_cast<vtkLabLightGrid*>(grid)->Deactivate(); });
  renderer->AddObserver(vtkCommand::EndEvent, end);
  return grid;
}

lablight::GridUniforms vtkLabLightGrid::Prepare(
  vtkRenderer* renderer, const lablight::LightRig& rig, lablight::ColorSpace space, bool keep)
{
  int width = 0, height = 0, x = 0, y = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  vtkMatrix4x4* m =
    renderer->GetActiveCamera()->GetProjectionTransformMatrix(double(width) / std::max(height, 1), -1, 1);
  std::array<double, 16> projection;
  std::copy(&m->Element[0][0], &m->Element[0][0] + 16, projection.begin());
  const lablight::CullingBound bound{ materialMax(renderer), space };
  // A few point lights are the shader's uniforms: the grid stays empty.
  const std::vector<lablight::LightParameters> gridded =
    rig.unrolledPointLights() < 0 ? rig.point : std::vector<lablight::LightParameters>{};
  std::vector<double> lights{ bound.materialMax, double(space) };
  for (const lablight::LightParameters& l : gridded)
  {
    lights.insert(lights.end(),
      { l.position[0], l.position[1], l.position[2], l.colour[0], l.colour[1], l.colour[2], l.ambient, l.specular,
        l.attenuation.constant, l.attenuation.linear, l.attenuation.quadratic, double(l.shadowMap) });
  }
  const lablight::CullingMode mode = lablight::cullingModeFromEnvironment();
  const bool changed = lights != this->Lights || projection != this->Projection || width != this->Width ||
    height != this->Height || mode != this->Mode;
  if (keep && !this->PointLights->GetHandle())
  {
    this->Lights.clear(); // textures to bind, no lights: the next Prepare builds them
    this->Upload(renderer, lablight::buildTileGrid({}, bound, projection, width, height, mode));
  }
  else if (!keep && (changed || !this->PointLights->GetHandle()))
  {
    this->Lights = lights;
    this->Projection = projection;
    this->Width = width;
    this->Height = height;
    this->Mode = mode;
    this->Upload(renderer, lablight::buildTileGrid(gridded, bound, projection, width, height, mode));
    ++this->Builds;
  }
  for (vtkTextureObject* texture : { this->PointLights.Get(), this->TileLists.Get(), this->TileIndices.Get() })
  {
    texture->Activate();
  }
  this->Uniforms.pointLights = this->PointLights->GetTextureUnit();
  this->Uniforms.tileLists = this->TileLists->GetTextureUnit();
  this->Uniforms.tileIndices = this->TileIndices->GetTextureUnit();
  return this->Uniforms;
}

void vtkLabLightGrid::Upload(vtkRenderer* renderer, const lablight::TileGrid& grid)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  std::vector<float> lights = grid.lights;
  const int count = int(lights.size()) / (4 * lablight::texelsPerLight);
  lights.resize(std::max<size_t>(
    lights.size(), 4 * lablight::texelsPerLight)); // no light: one blank texel row, as a texture needs one
  for (vtkTextureObject* texture : { this->PointLights.Get(), this->TileLists.Get(), this->TileIndices.Get() })
  {
    texture->SetContext(window);
  }
  this->PointLights->Create2DFromRaw(lablight::texelsPerLight, std::max(count, 1), 4, VTK_FLOAT, lights.data());
  this->TileLists->Create2DFromRaw(
    grid.tilesX, grid.tilesY * grid.slices, 2, VTK_FLOAT, const_cast<float*>(grid.tiles.data()));
  this->TileIndices->Create2DFromRaw(lablight::indexRow, int(grid.indices.size()) / lablight::indexRow, 1, VTK_FLOAT,
    const_cast<float*>(grid.indices.data()));
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      this->Uniforms.projection[c * 4 + r] = float(this->Projection[r * 4 + c]);
    }
  }
  this->Uniforms.tileScale = { float(this->Width) / grid.tileSize, float(this->Height) / grid.tileSize };
  this->Uniforms.tileCount = { float(grid.tilesX), float(grid.tilesY), float(grid.slices) };
  this->Uniforms.slicing = { grid.sliceScale, grid.sliceBias };
}

void vtkLabLightGrid::Deactivate()
{
  for (vtkTextureObject* texture : { this->PointLights.Get(), this->TileLists.Get(), this->TileIndices.Get() })
  {
    texture->Deactivate();
  }
}
