#include "vtkLabSceneImporter.h"

#include "LabImportedLights.h"
#include "LabLights.h"
#include "LabVtkMessages.h"
#include "vtkLabGLTFImporter.h"

#include <vtk3DSImporter.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkObjectFactory.h>
#include <vtkRenderer.h>
#include <vtkVRMLImporter.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

vtkStandardNewMacro(vtkLabSceneImporter);

namespace
{
std::string lowerExtension(const char* path)
{
  std::string extension = std::filesystem::path(path ? path : "").extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

vtkSmartPointer<vtkImporter> importerFor(const char* path)
{
  const std::string extension = lowerExtension(path);
  if (extension == ".gltf" || extension == ".glb")
  {
    auto gltf = vtkSmartPointer<vtkLabGLTFImporter>::New();
    gltf->SetFileName(path);
    return gltf;
  }
  if (extension == ".3ds")
  {
    auto threeDS = vtkSmartPointer<vtk3DSImporter>::New();
    threeDS->SetFileName(path);
    threeDS->ComputeNormalsOn();
    return threeDS;
  }
  auto vrml = vtkSmartPointer<vtkVRMLImporter>::New();
  vrml->SetFileName(path);
  return vrml;
}
}

vtkLabSceneImporter::~vtkLabSceneImporter()
{
  this->SetFileName(nullptr);
}

void vtkLabSceneImporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}

bool vtkLabSceneImporter::CanReadFile(const char* path)
{
  static const std::set<std::string> extensions{ ".gltf", ".glb", ".3ds", ".wrl" };
  return extensions.count(lowerExtension(path)) > 0;
}

int vtkLabSceneImporter::ImportBegin()
{
  this->ErrorMessage.clear();
  this->Warnings.clear();
  this->Actors.clear();
  this->Lights.clear();
  const std::string name = this->FileName ? this->FileName : "";
  std::error_code error;
  if (!CanReadFile(this->FileName))
  {
    this->ErrorMessage = name + ": cannot be imported: not a .gltf, .glb, .3ds or .wrl file";
  }
  else if (!std::filesystem::is_regular_file(name, error))
  {
    this->ErrorMessage = name + ": cannot be imported: no such file";
  }
  return this->ErrorMessage.empty();
}

void vtkLabSceneImporter::ImportActors(vtkRenderer* renderer)
{
  std::set<vtkActor*> before;
  vtkActorCollection* actors = renderer->GetActors();
  for (actors->InitTraversal(); vtkActor* actor = actors->GetNextActor();)
  {
    before.insert(actor);
  }
  const int lightsBefore = renderer->GetLights()->GetNumberOfItems();
  std::string problem;
  {
    lablight::CapturedVtkMessages messages;
    vtkSmartPointer<vtkImporter> importer = importerFor(this->FileName);
    importer->SetRenderWindow(renderer->GetRenderWindow());
    try
    {
      importer->Update();
    }
    catch (const std::exception& e) // vtkGLTFImporter's JSON parser and allocations throw
    {
      problem = e.what();
    }
    if (problem.empty() && !messages.errors().empty())
    {
      const std::string& first = messages.errors().front();
      const size_t colon = first.find(": ");
      problem = first.rfind("vtk", 0) == 0 && colon != std::string::npos ? first.substr(colon + 2) : first;
    }
    this->Warnings = messages.warnings();
  }
  vtkLightCollection* lights = renderer->GetLights();
  for (int i = lightsBefore; i < lights->GetNumberOfItems(); ++i)
  {
    this->Lights.emplace_back(vtkLight::SafeDownCast(lights->GetItemAsObject(i)));
  }
  actors = renderer->GetActors(); // the renderer makes the collection afresh from its props
  for (actors->InitTraversal(); vtkActor* actor = actors->GetNextActor();)
  {
    if (!before.count(actor))
    {
      this->Actors.emplace_back(actor);
    }
  }
  if (problem.empty() && !this->Actors.empty())
  {
    this->MakeLightsTheLabs(renderer);
    return;
  }
  for (vtkActor* actor : this->Actors)
  {
    renderer->RemoveActor(actor);
  }
  for (vtkLight* light : this->Lights)
  {
    renderer->RemoveLight(light);
  }
  this->Actors.clear();
  this->Lights.clear();
  this->ErrorMessage =
    std::string(this->FileName) + ": cannot be imported: " + (problem.empty() ? "no meshes" : problem);
}

void vtkLabSceneImporter::MakeLightsTheLabs(vtkRenderer* renderer)
{
  const std::vector<vtkLight*> file(this->Lights.begin(), this->Lights.end());
  const std::vector<lablight::LightParameters> lab = lablight::importedLights(file, nullptr);
  for (vtkLight* light : file)
  {
    renderer->RemoveLight(light);
  }
  this->Lights.clear();
  for (const lablight::LightParameters& light : lab)
  {
    this->Lights.emplace_back(lablight::makeLight(light));
    renderer->AddLight(this->Lights.back());
  }
}
