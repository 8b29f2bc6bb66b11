#include "LabDecimatedCopies.h"

#include "LabShading.h"
#include "vtkLabInstancedMapper.h"
#include "vtkLabPolyDataMapper.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricClustering.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace lablight
{
namespace
{
vtkSmartPointer<vtkPolyData> cluster(vtkPolyData* mesh)
{
  double bounds[6];
  mesh->GetBounds(bounds);
  const double longest = std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  const double bin = longest / LabDecimatedCopies::binsAlongLongestSide;
  int bins[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    bins[axis] = std::max(1, static_cast<int>(std::ceil((bounds[2 * axis + 1] - bounds[2 * axis]) / bin)));
  }
  vtkNew<vtkQuadricClustering> clustering;
  clustering->SetInputData(mesh);
  clustering->AutoAdjustNumberOfDivisionsOff();
  clustering->SetNumberOfDivisions(bins);
  vtkNew<vtkPolyDataNormals> normals; // smooth shading, as the full mesh's
  normals->SetInputConnection(clustering->GetOutputPort());
  normals->SplittingOff();
  normals->Update();
  return normals->GetOutput();
}

// A mapper of the same kind: an instanced mesh's copy is drawn at each of its placements.
vtkSmartPointer<vtkLabPolyDataMapper> copyMapperOf(vtkLabPolyDataMapper* full)
{
  auto* instanced = vtkLabInstancedMapper::SafeDownCast(full);
  if (!instanced)
  {
    return vtkSmartPointer<vtkLabPolyDataMapper>::New();
  }
  auto copy = vtkSmartPointer<vtkLabInstancedMapper>::New();
  vtkNew<vtkMatrix4x4> placement;
  for (vtkIdType i = 0; i < instanced->GetNumberOfInstances(); ++i)
  {
    instanced->GetInstance(i, placement);
    copy->AddInstance(placement);
  }
  return copy;
}
}

LabDecimatedCopies::LabDecimatedCopies(vtkRenderer* renderer, long long minTriangles)
{
  std::vector<vtkSmartPointer<vtkPolyData>> sources;
  forEachActor(renderer,
    [&](vtkActor* actor)
    {
      auto* mapper = vtkLabPolyDataMapper::SafeDownCast(actor->GetMapper());
      if (!mapper)
      {
        return;
      }
      mapper->Update();
      vtkPolyData* mesh = mapper->GetInput();
      if (!mesh || !mesh->GetPoints() || mesh->GetNumberOfPolys() < minTriangles)
      {
        return;
      }
      // The thread reads the points and triangles that the mapper draws: the bounds are
      // cached here, and the triangles get a cell array of their own (its traversal state).
      auto source = vtkSmartPointer<vtkPolyData>::New();
      source->SetPoints(mesh->GetPoints());
      vtkNew<vtkCellArray> polys;
      polys->ShallowCopy(mesh->GetPolys());
      source->SetPolys(polys);
      mesh->GetPoints()->GetBounds();
      source->GetBounds();
      sources.push_back(source);
      this->Meshes.push_back({ actor, mapper, nullptr });
    });
  if (sources.empty())
  {
    this->Ready = true;
    return;
  }
  this->Clustered = std::async(std::launch::async,
    [sources]
    {
      std::vector<vtkSmartPointer<vtkPolyData>> copies;
      for (vtkPolyData* source : sources)
      {
        copies.push_back(cluster(source));
      }
      return copies;
    });
}

LabDecimatedCopies::~LabDecimatedCopies()
{
  this->use(false);
  if (this->Clustered.valid())
  {
    this->Clustered.wait();
  }
}

bool LabDecimatedCopies::ready()
{
  if (this->Ready || !this->Clustered.valid() ||
    this->Clustered.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
  {
    return this->Ready;
  }
  const std::vector<vtkSmartPointer<vtkPolyData>> copies = this->Clustered.get();
  for (size_t i = 0; i < this->Meshes.size(); ++i)
  {
    Mesh& mesh = this->Meshes[i];
    mesh.copy = copyMapperOf(mesh.full);
    mesh.copy->vtkPolyDataMapper::ShallowCopy(mesh.full); // its colouring settings, then its own input
    mesh.copy->SetInputData(copies[i]);
  }
  this->Ready = true;
  return true;
}

void LabDecimatedCopies::use(bool decimated)
{
  decimated = decimated && this->ready() && !this->Meshes.empty();
  if (decimated == this->InUse)
  {
    return;
  }
  for (Mesh& mesh : this->Meshes)
  {
    if (decimated && mesh.actor->GetMapper() == mesh.full) // not one the keys have rebuilt since
    {
      mesh.copy->SetShadingModel(mesh.full->GetShadingModel()); // the look the keys gave it
      mesh.copy->SetColorSpace(mesh.full->GetColorSpace());
      mesh.copy->SetUseMaps(false); // it has no texture coordinates to read them with
      mesh.actor->SetMapper(mesh.copy);
    }
    else if (!decimated && mesh.actor->GetMapper() == mesh.copy)
    {
      mesh.actor->SetMapper(mesh.full);
    }
  }
  this->InUse = decimated;
}

vtkLabPolyDataMapper* LabDecimatedCopies::copyMapper(size_t i) const
{
  return this->Meshes[i].copy;
}

vtkActor* LabDecimatedCopies::actor(size_t i) const
{
  return this->Meshes[i].actor;
}
}
