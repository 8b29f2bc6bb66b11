#include "LabImportSummary.h"

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>

#include <set>

namespace labtest
{
ImportSummary summarize(vtkLabOBJImporter* importer)
{
  ImportSummary summary;
  std::set<vtkTexture*> textures;
  for (vtkActor* actor : importer->GetImportedActors())
  {
    vtkPolyData* mesh = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
    summary.triangles += mesh->GetNumberOfPolys();
    summary.lines += mesh->GetNumberOfLines();
    summary.vertices += mesh->GetNumberOfVerts();
    for (const auto& named : actor->GetProperty()->GetAllTextures())
    {
      textures.insert(named.second);
    }
  }
  summary.actors = importer->GetImportedActors().size();
  summary.textures = textures.size();
  return summary;
}

vtkSmartPointer<vtkLabOBJImporter> import(const std::string& file)
{
  auto importer = vtkSmartPointer<vtkLabOBJImporter>::New();
  importer->SetFileName(file.c_str());
  importer->Update();
  return importer;
}

vtkPolyData* meshOf(vtkLabOBJImporter* importer, size_t actor)
{
  return vtkPolyData::SafeDownCast(importer->GetImportedActors().at(actor)->GetMapper()->GetInput());
}

vtkProperty* propertyOf(vtkLabOBJImporter* importer, size_t actor)
{
  return importer->GetImportedActors().at(actor)->GetProperty();
}

std::string joined(const std::vector<std::string>& lines)
{
  std::string all;
  for (const std::string& line : lines)
  {
    all += line + "\n";
  }
  return all;
}
}
