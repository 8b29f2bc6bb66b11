#include "vtkLabOBJImporter.h"

#include "LabActorMaker.h"
#include "LabMappedFile.h"
#include "LabMtl.h"
#include "LabObjMesh.h"
#include "LabObjParse.h"
#include "LabTriangulate.h"

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <sstream>

namespace fs = std::filesystem;
using namespace lablight::obj;

vtkStandardNewMacro(vtkLabOBJImporter);

namespace
{
/// The MTL file an `mtllib` line names: the whole rest of the line (names with
/// spaces), else its first word that is a file (several names on one line).
fs::path findMtllib(const std::string& written, const fs::path& folder)
{
  std::error_code error;
  if (fs::is_regular_file(folder / written, error))
  {
    return folder / written;
  }
  std::istringstream words(written);
  for (std::string word; words >> word;)
  {
    if (fs::is_regular_file(folder / word, error))
    {
      return folder / word;
    }
  }
  return {};
}

/// The work of ImportBegin: the actors and parts of `model`, or an error in `report`.
void importModel(const fs::path& model, const char* fileNameMTL, const char* texturePath, MapRules mapRules,
  Diagnostics& report, std::vector<vtkSmartPointer<vtkActor>>& actors, std::vector<Part>& parts)
{
  if (model.empty())
  {
    report.error(0, "no file name given");
    return;
  }
  ObjData data;
  {
    lablight::MappedFile file;
    if (std::string why = file.open(model); !why.empty())
    {
      report.error(0, why);
      return;
    }
    ParseOptions options;
    options.done = [&file](const char* begin, const char* end) { file.release(begin, end); };
    options.read = [&file](const char* at, size_t bytes, char* into) { return file.read(at, bytes, into); };
    data = parseObj(file.text(), report, options);
  }
  if (report.failed())
  {
    return;
  }

  std::map<std::string, Material> materials;
  bool anyMtl = false;
  if (fileNameMTL && *fileNameMTL)
  {
    anyMtl = readMtl(fileNameMTL, materials, report);
  }
  else
  {
    for (const Mtllib& mtllib : data.mtllibs)
    {
      const fs::path file = findMtllib(mtllib.name, model.parent_path());
      if (file.empty())
      {
        report.warning(mtllib.line, "MTL file '" + mtllib.name + "' not found; default material");
      }
      else
      {
        anyMtl = readMtl(file, materials, report) || anyMtl;
      }
    }
    if (data.mtllibs.empty())
    {
      report.warning(0, "no mtllib: default material");
    }
  }

  ActorMaker maker(report, texturePath, std::move(mapRules));
  size_t fanned = 0;
  const std::vector<vtkSmartPointer<vtkPolyData>> meshes = buildMeshes(data, fanned);
  if (fanned > 0)
  {
    report.warning(0,
      std::to_string(fanned) + " polygon(s) of more than " + std::to_string(earClippingLimit) +
        " corners not simple (edges that cross, a corner repeated): triangulated as fans from their first corner");
  }
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    vtkPolyData* mesh = meshes[m];
    if (!mesh)
    {
      continue;
    }
    const std::string& name = data.materialNames[m];
    auto found = m == 0 ? materials.end() : materials.find(name);
    if (found == materials.end() && m != 0 && anyMtl)
    {
      report.warning(data.materialLines[m], "material '" + name + "' is not in the MTL; default material");
    }
    actors.push_back(maker.make(mesh, found != materials.end() ? found->second : defaultMaterial(name)));
  }
  if (actors.empty() && data.elementEnd.empty() && data.skippedElements == 0 && data.numberOfPositions() > 0 &&
    data.badPositions.empty())
  {
    report.detail(0, "vertices but no elements: imported as a point cloud");
    actors.push_back(maker.make(buildPointCloud(data), defaultMaterial("")));
  }
  if (actors.empty())
  {
    report.error(0,
      data.elementEnd.empty() && data.numberOfPositions() == 0
        ? "no vertices, faces, lines or points to import"
        : "nothing could be imported: every element was skipped");
  }
  parts = std::move(data.parts);
}
}

vtkLabOBJImporter::vtkLabOBJImporter() = default;

vtkLabOBJImporter::~vtkLabOBJImporter()
{
  this->SetFileName(nullptr);
  this->SetFileNameMTL(nullptr);
  this->SetTexturePath(nullptr);
  this->SetTextureRoot(nullptr);
}

int vtkLabOBJImporter::ImportBegin()
{
  this->ErrorMessage.clear();
  this->Warnings.clear();
  this->Details.clear();
  this->Parts.clear();
  this->Actors.clear();
  Diagnostics report;
  const fs::path model(this->FileName ? this->FileName : "");
  report.setFile(model.empty() ? "vtkLabOBJImporter" : model.filename().string());
  // Nothing thrown leaves Update: an import too large for memory is an error like any other.
  try
  {
    importModel(model, this->FileNameMTL, this->TexturePath,
      { this->MaxTexturePixels, this->TextureRoot ? this->TextureRoot : "" }, report, this->Actors, this->Parts);
  }
  catch (const std::bad_alloc&)
  {
    this->Actors.clear();
    report.error(0, "not enough memory to import it");
  }
  catch (const std::exception& e)
  {
    this->Actors.clear();
    report.error(0, std::string("cannot be imported (") + e.what() + ")");
  }
  this->ErrorMessage = report.errorLine();
  this->Warnings = report.warnings();
  this->Details = report.details();
  return report.failed() ? 0 : 1;
}

void vtkLabOBJImporter::ImportActors(vtkRenderer* renderer)
{
  for (vtkActor* actor : this->Actors)
  {
    renderer->AddActor(actor);
  }
}

std::string vtkLabOBJImporter::GetOutputsDescription()
{
  std::ostringstream out;
  for (vtkActor* actor : this->Actors)
  {
    out << "material '" << actor->GetProperty()->GetMaterialName() << "':\n"
        << vtkImporter::GetDataSetDescription(vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput()), vtkIndent(1));
  }
  return out.str();
}

void vtkLabOBJImporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileNameMTL: " << (this->FileNameMTL ? this->FileNameMTL : "(none)") << "\n";
  os << indent << "TexturePath: " << (this->TexturePath ? this->TexturePath : "(none)") << "\n";
  os << indent << "MaxTexturePixels: " << this->MaxTexturePixels << "\n";
  os << indent << "TextureRoot: " << (this->TextureRoot ? this->TextureRoot : "(none)") << "\n";
  os << indent << "ErrorMessage: " << (this->ErrorMessage.empty() ? "(none)" : this->ErrorMessage) << "\n";
  os << indent << "Warnings: " << this->Warnings.size() << "\n";
  os << indent << "Details: " << this->Details.size() << "\n";
  os << indent << "Parts: " << this->Parts.size() << "\n";
  os << indent << "Actors: " << this->Actors.size() << "\n";
}
