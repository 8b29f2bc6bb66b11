#include "LabModels.h"

#include "LabError.h"
#include "LabExitCode.h"
#include "LabScene.h"
#include "vtkLabOBJImporter.h"

#include <vtkActor.h>
#include <vtkRenderer.h>

#include <iostream>

namespace lablight
{
std::vector<vtkSmartPointer<vtkActor>> importActors(const std::string& path, vtkRenderer* renderer, ImportLog log)
{
  if (std::string why = fileProblem(path); !why.empty())
  {
    throw Error(exitcode::badInput, why);
  }
  vtkNew<vtkLabOBJImporter> importer;
  importer->SetFileName(path.c_str());
  importer->SetMaxTexturePixels(log.maxTexturePixels);
  importer->SetTextureRoot(log.textureRoot.empty() ? nullptr : log.textureRoot.c_str());
  importer->SetRenderWindow(renderer->GetRenderWindow());
  importer->Update();
  const auto print = [](const std::vector<std::string>& lines)
  {
    for (const std::string& line : lines)
    {
      std::cerr << "lablight: warning: " << line << "\n";
    }
  };
  if (!importer->GetErrorMessage().empty())
  {
    throw Error(exitcode::badInput, importer->GetErrorMessage());
  }
  if (log.warnings)
  {
    print(importer->GetWarnings());
  }
  if (log.details)
  {
    print(importer->GetDetails());
  }
  return importer->GetImportedActors();
}
}
