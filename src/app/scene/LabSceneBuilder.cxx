#include "LabSceneBuilder.h"

#include "LabDataActors.h"
#include "LabDataFiles.h"
#include "LabImportedLights.h"
#include "LabLights.h"
#include "LabShading.h"
#include "vtkLabInstancedMapper.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>

namespace lablight
{
namespace
{
vtkSmartPointer<vtkMatrix4x4> placement(const Vec3& position, const Vec3& rotation, const Vec3& scale)
{
  vtkNew<vtkTransform> transform;
  transform->PostMultiply(); // each call applies after the previous ones
  transform->Scale(scale.data());
  transform->RotateX(rotation[0]);
  transform->RotateY(rotation[1]);
  transform->RotateZ(rotation[2]);
  transform->Translate(position.data());
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  matrix->DeepCopy(transform->GetMatrix());
  return matrix;
}

// glTF is made for the sRGB look (its colour textures encoded, its factors linear, the image
// encoded for display): a scene of glTF files alone gets it unless it or --color-space says.
bool onlyGltf(const Scene& scene)
{
  return !scene.objects.empty() && scene.scatters.empty() &&
    std::all_of(scene.objects.begin(), scene.objects.end(),
      [](const ObjectSpec& object)
      {
        const std::string extension = lowerExtension(object.model);
        return extension == ".gltf" || extension == ".glb";
      });
}

// One part's geometry, settings and no copy yet: each placement adds one.
vtkSmartPointer<vtkLabInstancedMapper> instancedMapper(vtkMapper* mapper)
{
  auto instanced = vtkSmartPointer<vtkLabInstancedMapper>::New();
  instanced->vtkPolyDataMapper::ShallowCopy(mapper);
  return instanced;
}

// The models of a scene, each imported once; later copies share mapper and materials.
class Models
{
public:
  Models(vtkRenderer* renderer, ImportLog log, const Progress& progress, size_t total, Copies copies)
    : Renderer(renderer)
    , Log(log)
    , Report(progress)
    , Total(total)
    , Drawn(copies)
  {
  }

  // A data file or another tool's scene: read for each object, as each has its own look.
  void placeData(const ObjectSpec& object, vtkMatrix4x4* matrix, std::vector<BuiltData>& data)
  {
    if (this->Report)
    {
      this->Report(this->Placed++, this->Total);
    }
    std::vector<vtkSmartPointer<vtkActor>> actors;
    if (isImportedScene(object.model))
    {
      ImportedScene scene = importScene(object.model, this->Renderer);
      actors = scene.actors;
      std::vector<vtkLight*> lights(scene.lights.begin(), scene.lights.end());
      for (const LightParameters& light : lablight::importedLights(lights, matrix))
      {
        this->Lights.push_back(light);
      }
    }
    else
    {
      BuiltData built{ object.model, object.look, readDataFile(object.model), {}, matrix };
      built.built = dataActors(built.path, built.blocks, built.look);
      actors = built.built.actors;
      data.push_back(built);
      for (vtkActor* actor : actors)
      {
        this->Renderer->AddActor(actor);
      }
    }
    for (vtkActor* actor : actors)
    {
      // After the file's own placement of the actor (a glTF node's transform), if any.
      if (vtkMatrix4x4* own = actor->GetUserMatrix())
      {
        vtkNew<vtkMatrix4x4> placed;
        vtkMatrix4x4::Multiply4x4(matrix, own, placed);
        actor->SetUserMatrix(placed);
        continue;
      }
      actor->SetUserMatrix(matrix);
    }
  }

  void place(const std::string& path, vtkMatrix4x4* matrix)
  {
    if (this->Report)
    {
      this->Report(this->Placed++, this->Total);
    }
    auto found = this->Imported.find(path);
    const bool first = found == this->Imported.end();
    if (first)
    {
      std::vector<vtkSmartPointer<vtkActor>> actors = importActors(path, this->Renderer, this->Log);
      if (this->Drawn == Copies::Instanced)
      {
        for (vtkActor* actor : actors)
        {
          actor->SetMapper(instancedMapper(actor->GetMapper()));
        }
      }
      found = this->Imported.emplace(path, actors).first;
    }
    for (vtkActor* original : found->second)
    {
      if (auto* instanced = vtkLabInstancedMapper::SafeDownCast(original->GetMapper()))
      {
        instanced->AddInstance(matrix);
      }
      else if (first)
      {
        original->SetUserMatrix(matrix);
      }
      else
      {
        vtkNew<vtkActor> copy;
        copy->SetMapper(original->GetMapper());
        copy->SetProperty(original->GetProperty());
        copy->SetTexture(original->GetTexture());
        copy->SetUserMatrix(matrix);
        this->Renderer->AddActor(copy);
      }
    }
  }

  /// The lights of the other tools' scenes placed, in the lab's terms.
  const std::vector<LightParameters>& importedLights() const { return this->Lights; }

private:
  vtkRenderer* Renderer;
  ImportLog Log;
  const Progress& Report;
  size_t Total;
  Copies Drawn;
  size_t Placed = 0;
  std::map<std::string, std::vector<vtkSmartPointer<vtkActor>>> Imported;
  std::vector<LightParameters> Lights;
};

// A uniform number in [0, 1) from 32 random bits: the same on every platform, unlike
// std::uniform_real_distribution.
double unit(std::mt19937& random)
{
  return static_cast<double>(random()) / 4294967296.0;
}

double distance(const Vec3& a, const Vec3& b)
{
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

// The copies placed so far, filed in cubes of min_distance, so that a new one is checked
// against its neighbours only and a large count stays fast.
class Spacing
{
public:
  explicit Spacing(double minimum)
    : Minimum(minimum)
  {
  }

  bool roomFor(const Vec3& position) const
  {
    if (this->Minimum <= 0)
    {
      return true;
    }
    const Cell centre = this->cellOf(position);
    for (long long dx = -1; dx <= 1; ++dx)
    {
      for (long long dy = -1; dy <= 1; ++dy)
      {
        for (long long dz = -1; dz <= 1; ++dz)
        {
          auto found = this->Cells.find({ centre[0] + dx, centre[1] + dy, centre[2] + dz });
          if (found == this->Cells.end())
          {
            continue;
          }
          for (const Vec3& other : found->second)
          {
            if (distance(position, other) < this->Minimum)
            {
              return false;
            }
          }
        }
      }
    }
    return true;
  }

  void add(const Vec3& position)
  {
    if (this->Minimum > 0)
    {
      this->Cells[this->cellOf(position)].push_back(position);
    }
  }

private:
  using Cell = std::array<long long, 3>;

  Cell cellOf(const Vec3& position) const
  {
    Cell cell;
    for (int k = 0; k < 3; ++k)
    {
      cell[k] = static_cast<long long>(std::floor(std::clamp(position[k] / this->Minimum, -1e15, 1e15)));
    }
    return cell;
  }

  double Minimum;
  std::map<Cell, std::vector<Vec3>> Cells;
};

void scatter(const ScatterSpec& spec, Models& models)
{
  constexpr int tries = 200; // draws per copy before it stands wherever the last one fell
  std::mt19937 random(spec.seed);
  Spacing spacing(spec.minDistance);
  for (int i = 0; i < spec.count; ++i)
  {
    Vec3 position;
    for (int attempt = 0; attempt < tries; ++attempt)
    {
      for (int k = 0; k < 3; ++k)
      {
        position[k] = spec.min[k] + unit(random) * (spec.max[k] - spec.min[k]);
      }
      if (spacing.roomFor(position))
      {
        break;
      }
    }
    spacing.add(position);
    const double yaw = unit(random) * 360.0;
    const Vec3 rotation{ 0, spec.randomYaw ? yaw : 0.0, 0 };
    models.place(spec.model, placement(position, rotation, { spec.scale, spec.scale, spec.scale }));
  }
}

double sceneDiagonal(vtkRenderer* renderer)
{
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  if (bounds[0] > bounds[1])
  {
    return 1.0;
  }
  return std::sqrt(
    std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) + std::pow(bounds[5] - bounds[4], 2));
}

// A small unlit sphere in the light's colour where a point light stands.
vtkSmartPointer<vtkActor> marker(const LightParameters& light, double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  const double brightest = std::max({ light.colour[0], light.colour[1], light.colour[2], 1.0 });
  actor->GetProperty()->SetColor(light.colour[0] / brightest, light.colour[1] / brightest, light.colour[2] / brightest);
  actor->SetPosition(light.position[0], light.position[1], light.position[2]);
  actor->SetPickable(false);
  // Drawn in VTK's translucent pass, which shadow maps do not see: a marker around its light
  // would shadow the whole scene, and VTK's shadow code does not compile for unlit actors.
  actor->ForceTranslucentOn();
  return actor;
}
}

std::vector<LightParameters> defaultLightRig()
{
  // A white matte surface facing the key light gets 0.65 (0.1 + 1) from it and 0.25 (0.05 +
  // 0.62) from the fill, 0.88 in all: bright without clipping, as the lab's a + N.L would at 1.
  LightParameters key;
  key.direction = { 0.35, -0.45, -1 };
  key.colour = { 0.65, 0.65, 0.65 };
  key.ambient = 0.1;
  key.followCamera = true;
  LightParameters fill = key; // softer, from the right, so that the key light's shadow side shows
  fill.direction = { -0.6, -0.1, -1 };
  fill.colour = { 0.25, 0.25, 0.28 };
  fill.ambient = 0.05;
  fill.specular = 0.1;
  return { key, fill };
}

BuiltScene buildScene(
  const Scene& scene, vtkRenderer* renderer, ImportLog log, const Progress& progress, bool maps, Copies copies)
{
  size_t total = scene.objects.size();
  for (const ScatterSpec& spec : scene.scatters)
  {
    total += static_cast<size_t>(spec.count);
  }
  Models models(renderer, log, progress, total, copies);
  BuiltScene built;
  for (const ObjectSpec& object : scene.objects)
  {
    vtkSmartPointer<vtkMatrix4x4> matrix = placement(object.position, object.rotation, object.scale);
    if (isDataFile(object.model) || isImportedScene(object.model))
    {
      models.placeData(object, matrix, built.data);
    }
    else
    {
      models.place(object.model, matrix);
    }
  }
  for (const ScatterSpec& spec : scene.scatters)
  {
    scatter(spec, models);
  }
  if (scene.background)
  {
    renderer->SetBackground(scene.background->data());
  }
  if (progress)
  {
    progress(total, total);
  }
  built.size = sceneDiagonal(renderer);
  // The scene's (or --light's) lights, else the other tools' scenes' own, else the default rig.
  built.specs = scene.lights                        ? *scene.lights
    : !models.importedLights().empty() ? models.importedLights()
                                       : defaultLightRig();
  for (LightParameters& spec : built.specs)
  {
    spec.shadows = spec.shadows || scene.shadowsForAll;
  }
  for (const LightParameters& spec : built.specs)
  {
    built.lights.push_back(makeLight(spec));
    renderer->AddLight(built.lights.back());
    const bool placed = spec.isPositional() && !spec.followCamera;
    built.markers.push_back(placed ? marker(spec, 0.004 * built.size) : nullptr);
  }
  built.model = scene.shading.value_or(ShadingModel::BlinnPhong);
  built.maps = maps;
  applyLabShading(renderer, built.model);
  built.shadows =
    std::any_of(built.specs.begin(), built.specs.end(), [](const LightParameters& l) { return l.shadows; });
  ShadowSettings shadowMaps;
  shadowMaps.resolution = scene.shadowResolution.value_or(shadowMaps.resolution);
  shadowMaps.kernel = scene.shadowKernel.value_or(shadowMaps.kernel);
  setShadowSettings(renderer, shadowMaps);
  built.colorSpace = scene.colorSpace.value_or(onlyGltf(scene) ? ColorSpace::SRGB : ColorSpace::Linear);
  setLabLook(renderer, { built.model, maps, built.colorSpace });
  for (vtkActor* markerActor : built.markers)
  {
    if (markerActor)
    {
      renderer->AddActor(markerActor); // after the lab shading: markers stay unlit
    }
  }
  for (const BuiltData& data : built.data)
  {
    if (data.built.scalarBar)
    {
      renderer->AddActor2D(data.built.scalarBar);
    }
  }
  placeCamera(scene.camera, renderer);
  return built;
}

void rebuildData(
  BuiltData& data, const DataLook& look, vtkRenderer* renderer, ShadingModel model, bool maps, ColorSpace colorSpace)
{
  DataActors rebuilt = dataActors(data.path, data.blocks, look);
  for (vtkActor* actor : data.built.actors)
  {
    renderer->RemoveActor(actor);
  }
  if (data.built.scalarBar)
  {
    renderer->RemoveActor2D(data.built.scalarBar);
  }
  for (vtkActor* actor : rebuilt.actors)
  {
    actor->SetUserMatrix(data.matrix);
    renderer->AddActor(actor);
    applyLabShading(actor, model);
    setLabLook(actor, { model, maps, colorSpace });
  }
  if (rebuilt.scalarBar)
  {
    renderer->AddActor2D(rebuilt.scalarBar);
  }
  data.look = look;
  data.built = rebuilt;
}

void placeCamera(const CameraSpec& spec, vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  // From the front and above: VTK's view from +z with +y up, turned so that +y becomes the up
  // axis, then raised towards it by defaultCameraElevation.
  const Vec3 axis = spec.upAxis.value_or(Vec3{ 0, 1, 0 });
  const double front[3] = { 0, -axis[2], axis[2] == 0 ? 1.0 : 0.0 };
  const double raised = vtkMath::RadiansFromDegrees(defaultCameraElevation);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(front[0] * std::cos(raised) + axis[0] * std::sin(raised),
    front[1] * std::cos(raised) + axis[1] * std::sin(raised), front[2] * std::cos(raised) + axis[2] * std::sin(raised));
  camera->SetViewUp(axis.data());
  renderer->ResetCamera(); // fits the scene at VTK's 30 degrees
  if (spec.viewAngle)
  {
    camera->SetViewAngle(*spec.viewAngle);
    const double half = vtkMath::RadiansFromDegrees(*spec.viewAngle / 2);
    camera->Dolly(std::tan(half) / std::tan(vtkMath::RadiansFromDegrees(15.0))); // fits it again
  }
  if (spec.position)
  {
    camera->SetPosition(spec.position->data());
  }
  if (spec.focalPoint)
  {
    camera->SetFocalPoint(spec.focalPoint->data());
  }
  if (spec.viewUp)
  {
    camera->SetViewUp(spec.viewUp->data());
  }
  double up[3];
  double forward[3];
  double side[3];
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(forward);
  vtkMath::Cross(forward, up, side);
  if (vtkMath::Norm(side) < 1e-6) // an up along the line of sight: take the nearest axis across it
  {
    const bool vertical = std::abs(forward[1]) > 0.9;
    camera->SetViewUp(0, vertical ? 0 : 1, vertical ? -1 : 0);
  }
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
}
}
