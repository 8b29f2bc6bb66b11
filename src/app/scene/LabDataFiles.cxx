#include "LabDataFiles.h"

#include "LabError.h"
#include "LabExitCode.h"
#include "LabFileChecks.h"
#include "LabPlyColours.h"
#include "LabScene.h"
#include "vtkLabOutputWindow.h"
#include "vtkLabSceneImporter.h"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataSet.h>
#include <vtkDataSetReader.h>
#include <vtkExecutive.h>
#include <vtkLight.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLMultiBlockDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLRectilinearGridReader.h>
#include <vtkXMLStructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <new>
#include <set>

namespace lablight
{
namespace
{
// VTK's errors while a file is read, kept as lines instead of printed.
class CapturedErrors
{
public:
  CapturedErrors()
    : Previous(vtkOutputWindow::GetInstance())
  {
    auto* lab = vtkLabOutputWindow::SafeDownCast(this->Previous);
    this->Window->SetVerbose(lab && lab->GetVerbose());
    this->Window->SetCapture(&this->Lines, &this->Warnings);
    vtkOutputWindow::SetInstance(this->Window);
  }
  ~CapturedErrors() { vtkOutputWindow::SetInstance(this->Previous); }
  CapturedErrors(const CapturedErrors&) = delete;
  CapturedErrors& operator=(const CapturedErrors&) = delete;

  // The first error, without the VTK class that printed it; empty when none. VTK's legacy
  // reader reports a short read as a warning that says "Error".
  std::string first() const
  {
    std::string line = this->Lines.empty() ? std::string() : this->Lines.front();
    for (const std::string& warning : this->Warnings)
    {
      if (line.empty() && warning.find("Error") != std::string::npos)
      {
        line = warning;
      }
    }
    if (line.empty())
    {
      return {};
    }
    const size_t colon = line.find(": ");
    return line.rfind("vtk", 0) == 0 && colon != std::string::npos ? line.substr(colon + 2) : line;
  }

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkNew<vtkLabOutputWindow> Window;
  std::vector<std::string> Lines;
  std::vector<std::string> Warnings;
};

vtkSmartPointer<vtkAlgorithm> readerFor(const std::string& path)
{
  const std::string extension = lowerExtension(path);
  auto named = [&path](auto reader)
  {
    reader->SetFileName(path.c_str());
    return vtkSmartPointer<vtkAlgorithm>(reader);
  };
  if (extension == ".vtp")
  {
    return named(vtkSmartPointer<vtkXMLPolyDataReader>::New());
  }
  if (extension == ".vtu")
  {
    return named(vtkSmartPointer<vtkXMLUnstructuredGridReader>::New());
  }
  if (extension == ".vts")
  {
    return named(vtkSmartPointer<vtkXMLStructuredGridReader>::New());
  }
  if (extension == ".vtr")
  {
    return named(vtkSmartPointer<vtkXMLRectilinearGridReader>::New());
  }
  if (extension == ".vti")
  {
    return named(vtkSmartPointer<vtkXMLImageDataReader>::New());
  }
  if (extension == ".vtm")
  {
    return named(vtkSmartPointer<vtkXMLMultiBlockDataReader>::New());
  }
  if (extension == ".vtk")
  {
    auto reader = vtkSmartPointer<vtkDataSetReader>::New();
    reader->ReadAllScalarsOn(); // every array, not only the first of each kind
    reader->ReadAllVectorsOn();
    reader->ReadAllNormalsOn();
    reader->ReadAllTensorsOn();
    reader->ReadAllColorScalarsOn();
    reader->ReadAllTCoordsOn();
    reader->ReadAllFieldsOn();
    return named(reader);
  }
  if (extension == ".stl")
  {
    return named(vtkSmartPointer<vtkSTLReader>::New());
  }
  if (extension == ".ply")
  {
    return named(vtkSmartPointer<vtkPLYReader>::New());
  }
  return nullptr;
}

void collectBlocks(vtkDataObject* data, std::vector<vtkSmartPointer<vtkDataSet>>& blocks)
{
  if (auto* set = vtkDataSet::SafeDownCast(data))
  {
    if (set->GetNumberOfCells() > 0)
    {
      blocks.emplace_back(set);
    }
    return;
  }
  auto* composite = vtkCompositeDataSet::SafeDownCast(data);
  if (!composite)
  {
    return;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    collectBlocks(it->GetCurrentDataObject(), blocks);
  }
}
}

std::string lowerExtension(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool isDataFile(const std::string& path)
{
  static const std::set<std::string> extensions{ ".vtp", ".vtu", ".vts", ".vtr", ".vti", ".vtk", ".vtm", ".stl",
    ".ply" };
  return extensions.count(lowerExtension(path)) > 0;
}

bool isImportedScene(const std::string& path)
{
  return vtkLabSceneImporter::CanReadFile(path.c_str());
}

std::vector<vtkSmartPointer<vtkDataSet>> readDataFile(const std::string& path)
{
  if (std::string why = fileProblem(path); !why.empty())
  {
    throw Error(exitcode::badInput, why);
  }
  const std::string extension = lowerExtension(path);
  if (std::string why = extension == ".stl" ? stlProblem(path)
        : extension == ".ply"               ? plyProblem(path)
                                            : "";
      !why.empty())
  {
    throw Error(exitcode::badInput, path + ": " + why);
  }
  vtkSmartPointer<vtkAlgorithm> reader = readerFor(path);
  if (!reader)
  {
    throw Error(exitcode::badInput, path + ": not a data file lablight reads");
  }
  std::string problem;
  {
    CapturedErrors errors;
    int updated = 0;
    try
    {
      updated = reader->GetExecutive()->Update();
    }
    catch (const std::bad_alloc&) // the XML readers allocate what the file declares
    {
      problem = "it declares more data than this machine's memory holds";
    }
    problem = problem.empty() ? errors.first() : problem;
    if (problem.empty() && (!updated || reader->GetErrorCode() != 0))
    {
      problem = "the reader failed";
    }
  }
  if (!problem.empty())
  {
    throw Error(exitcode::badInput, path + ": cannot be read: " + problem);
  }
  std::vector<vtkSmartPointer<vtkDataSet>> blocks;
  collectBlocks(reader->GetOutputDataObject(0), blocks);
  int components = 0;
  const std::vector<double> colours = extension == ".ply" ? plyFloatColours(path, components) : std::vector<double>{};
  for (vtkDataSet* block : colours.empty() ? std::vector<vtkSmartPointer<vtkDataSet>>{} : blocks)
  {
    setPlyFloatColours(block, colours, components);
  }
  if (blocks.empty())
  {
    throw Error(exitcode::badInput, path + ": no cells to draw");
  }
  return blocks;
}

ImportedScene importScene(const std::string& path, vtkRenderer* renderer)
{
  if (std::string why = fileProblem(path); !why.empty())
  {
    throw Error(exitcode::badInput, why);
  }
  vtkNew<vtkLabSceneImporter> importer;
  importer->SetFileName(path.c_str());
  importer->SetRenderWindow(renderer->GetRenderWindow());
  importer->Update();
  if (!importer->GetErrorMessage().empty())
  {
    throw Error(exitcode::badInput, importer->GetErrorMessage());
  }
  auto* lab = vtkLabOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance());
  for (const std::string& warning : lab && lab->GetVerbose() ? importer->GetWarnings() : std::vector<std::string>{})
  {
    std::cerr << "lablight: VTK warning: " << warning << "\n";
  }
  ImportedScene scene{ importer->GetImportedActors(), importer->GetImportedLights() };
  for (vtkLight* light : scene.lights)
  {
    renderer->RemoveLight(light);
  }
  return scene;
}
}
