#include "LabDataActors.h"

#include "LabError.h"
#include "LabExitCode.h"
#include "vtkLabShading.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourFilter.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkFlyingEdges3D.h>
#include <vtkGeometryFilter.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <limits>

namespace lablight
{
namespace
{
[[noreturn]] void fail(const std::string& path, const std::string& why)
{
  throw Error(exitcode::badInput, path + ": " + why);
}

// "point arrays: p, T; cell arrays: none".
std::string arrayList(const std::vector<vtkSmartPointer<vtkDataSet>>& blocks)
{
  std::vector<std::string> point;
  std::vector<std::string> cell;
  for (const ScalarsChoice& choice : arrayChoices(blocks))
  {
    (choice.association == ScalarsChoice::Association::Point ? point : cell).push_back(choice.name);
  }
  const auto join = [](const std::vector<std::string>& names)
  {
    std::string text;
    for (const std::string& name : names)
    {
      text += (text.empty() ? "" : ", ") + name;
    }
    return text.empty() ? std::string("none") : text;
  };
  return "point arrays: " + join(point) + "; cell arrays: " + join(cell);
}

// The array the choice names in this data, and whether it is a cell array.
vtkDataArray* findArray(vtkDataSet* data, const ScalarsChoice& choice, bool& cells)
{
  using Association = ScalarsChoice::Association;
  if (choice.association != Association::Cell)
  {
    if (vtkDataArray* array = data->GetPointData()->GetArray(choice.name.c_str()))
    {
      cells = false;
      return array;
    }
  }
  if (choice.association != Association::Point)
  {
    if (vtkDataArray* array = data->GetCellData()->GetArray(choice.name.c_str()))
    {
      cells = true;
      return array;
    }
  }
  return nullptr;
}

// The point array that --iso contours: the one named, else the active scalars, else the first.
std::string isoArrayOf(const std::string& path, vtkDataSet* data, const DataLook& look)
{
  vtkPointData* points = data->GetPointData();
  if (look.isoArray)
  {
    if (!points->GetArray(look.isoArray->c_str()))
    {
      fail(path, "iso: no point array '" + *look.isoArray + "'");
    }
    return *look.isoArray;
  }
  if (points->GetScalars() && points->GetScalars()->GetName())
  {
    return points->GetScalars()->GetName();
  }
  for (int i = 0; i < points->GetNumberOfArrays(); ++i)
  {
    if (points->GetArray(i) && points->GetArrayName(i))
    {
      return points->GetArrayName(i);
    }
  }
  fail(path, "iso: the data has no point array to contour");
}

vtkSmartPointer<vtkPolyData> isosurfaces(const std::string& path, vtkDataSet* data, const DataLook& look)
{
  const std::string name = isoArrayOf(path, data, look);
  auto* image = vtkImageData::SafeDownCast(data);
  vtkSmartPointer<vtkPolyDataAlgorithm> filter;
  if (image && image->GetDataDimension() == 3)
  {
    auto edges = vtkSmartPointer<vtkFlyingEdges3D>::New();
    edges->InterpolateAttributesOn(); // the other arrays, for --scalars to colour by
    edges->ComputeNormalsOn();
    for (size_t i = 0; i < look.iso->size(); ++i)
    {
      edges->SetValue(static_cast<int>(i), (*look.iso)[i]);
    }
    filter = edges;
  }
  else
  {
    auto contour = vtkSmartPointer<vtkContourFilter>::New();
    contour->ComputeNormalsOn();
    for (size_t i = 0; i < look.iso->size(); ++i)
    {
      contour->SetValue(static_cast<int>(i), (*look.iso)[i]);
    }
    filter = contour;
  }
  filter->SetInputData(data);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name.c_str());
  filter->Update();
  return filter->GetOutput();
}

vtkSmartPointer<vtkPolyData> surfaceOf(vtkDataSet* data)
{
  if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    return poly;
  }
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetNonlinearSubdivisionLevel(2); // quadratic cells drawn curved
  surface->SetInputData(data);
  surface->Update();
  if (surface->GetOutput()->GetNumberOfCells() > 0)
  {
    return surface->GetOutput();
  }
  vtkNew<vtkGeometryFilter> geometry; // 1D structured data, which the surface filter drops: its lines
  geometry->SetInputData(data);
  geometry->Update();
  return geometry->GetOutput();
}

bool directColours(vtkDataArray* array, const ScalarsChoice& choice)
{
  const int components = array->GetNumberOfComponents();
  return vtkUnsignedCharArray::SafeDownCast(array) && (components == 3 || components == 4) && choice.component < 0 &&
    !choice.magnitude;
}

void applyMaterial(vtkProperty* property, const DataLook& look, bool coloured)
{
  const MaterialSpec material = look.material.value_or(MaterialSpec{});
  const Vec3 kd = coloured ? Vec3{ 1, 1, 1 } : material.kd.value_or(Vec3{ 1, 1, 1 }); // coloured: the map is Kd
  const Vec3 ks = material.ks.value_or(Vec3{ dataSpecular, dataSpecular, dataSpecular });
  property->SetDiffuse(1);
  property->SetDiffuseColor(kd.data());
  property->SetSpecular(1);
  property->SetSpecularColor(ks.data());
  vtkLabShading::SetShininess(property, material.ns.value_or(32));
  const Vec3 ke = material.emission.value_or(Vec3{ 0, 0, 0 });
  vtkLabShading::SetEmission(property, ke.data());
  property->SetOpacity(look.opacity.value_or(1));
  switch (look.representation.value_or(Representation::Surface))
  {
    case Representation::Surface:
      property->SetRepresentationToSurface();
      break;
    case Representation::Wireframe:
      property->SetRepresentationToWireframe();
      break;
    case Representation::Points:
      property->SetRepresentationToPoints();
      break;
    case Representation::SurfaceWithEdges:
      property->SetRepresentationToSurface();
      property->EdgeVisibilityOn();
      break;
  }
  property->SetPointSize(look.pointSize.value_or(property->GetPointSize()));
  property->SetLineWidth(look.lineWidth.value_or(property->GetLineWidth()));
}
}

std::vector<ScalarsChoice> arrayChoices(const std::vector<vtkSmartPointer<vtkDataSet>>& blocks)
{
  std::vector<ScalarsChoice> choices;
  const auto add = [&choices](vtkFieldData* data, ScalarsChoice::Association association)
  {
    for (int i = 0; i < data->GetNumberOfArrays(); ++i)
    {
      const char* name = data->GetArrayName(i);
      const bool known = std::any_of(choices.begin(), choices.end(),
        [&](const ScalarsChoice& c) { return name && c.association == association && c.name == name; });
      if (data->GetArray(i) && name && !known)
      {
        ScalarsChoice choice;
        choice.association = association;
        choice.name = name;
        choices.push_back(choice);
      }
    }
  };
  for (vtkDataSet* block : blocks)
  {
    add(block->GetPointData(), ScalarsChoice::Association::Point);
  }
  for (vtkDataSet* block : blocks)
  {
    add(block->GetCellData(), ScalarsChoice::Association::Cell);
  }
  return choices;
}

DataActors dataActors(
  const std::string& path, const std::vector<vtkSmartPointer<vtkDataSet>>& blocks, const DataLook& look)
{
  std::vector<vtkSmartPointer<vtkPolyData>> surfaces;
  for (vtkDataSet* block : blocks)
  {
    surfaces.push_back(look.iso ? isosurfaces(path, block, look) : surfaceOf(block));
  }
  // The array in each surface, and the range over all of them.
  std::vector<vtkDataArray*> arrays(surfaces.size(), nullptr);
  std::vector<bool> cells(surfaces.size(), false);
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  if (look.scalars)
  {
    const ScalarsChoice& choice = *look.scalars;
    for (size_t i = 0; i < surfaces.size(); ++i)
    {
      bool cellArray = false;
      arrays[i] = findArray(surfaces[i], choice, cellArray);
      cells[i] = cellArray;
      if (!arrays[i])
      {
        continue;
      }
      const int components = arrays[i]->GetNumberOfComponents();
      if (choice.component >= components)
      {
        fail(path,
          "array '" + choice.name + "' has " + std::to_string(components) + " component" +
            (components == 1 ? "" : "s") + "; component " + std::to_string(choice.component) + " is beyond them");
      }
      double range[2];
      arrays[i]->GetRange(
        range, choice.magnitude || (choice.component < 0 && components > 1) ? -1 : std::max(0, choice.component));
      low = std::min(low, range[0]);
      high = std::max(high, range[1]);
    }
    if (std::none_of(arrays.begin(), arrays.end(), [](vtkDataArray* a) { return a; }))
    {
      fail(path, "no array '" + describeScalars(choice) + "' (" + arrayList(blocks) + ")");
    }
  }
  if (look.range)
  {
    low = (*look.range)[0];
    high = (*look.range)[1];
  }
  if (!(low <= high)) // an array with no finite values
  {
    low = high = 0;
  }
  DataActors built;
  vtkSmartPointer<vtkColorTransferFunction> colormap =
    makeColormap(look.colormap.value_or(Colormap::Viridis), low, high);
  const Vec3 nan = look.nanColour.value_or(Vec3{ 0.5, 0.5, 0.5 });
  colormap->SetNanColor(nan[0], nan[1], nan[2]);
  if (look.scalars)
  {
    const ScalarsChoice& choice = *look.scalars;
    if (choice.component >= 0)
    {
      colormap->SetVectorModeToComponent();
      colormap->SetVectorComponent(choice.component);
    }
    else
    {
      colormap->SetVectorModeToMagnitude();
    }
  }
  for (size_t i = 0; i < surfaces.size(); ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(surfaces[i]);
    mapper->ScalarVisibilityOff();
    vtkDataArray* colours = arrays[i];
    vtkDataArray* active = surfaces[i]->GetPointData()->GetScalars();
    if (!look.scalars && active && directColours(active, ScalarsChoice{}))
    {
      colours = active; // a file's own RGB(A) colours (PLY's) are shown as they are
    }
    if (colours)
    {
      mapper->ScalarVisibilityOn();
      if (colours->GetName())
      {
        mapper->SetScalarMode(cells[i] ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
        mapper->SelectColorArray(colours->GetName());
      }
      else
      {
        mapper->SetScalarModeToUsePointData(); // the active, unnamed colours
      }
      const bool direct = directColours(colours, look.scalars.value_or(ScalarsChoice{}));
      mapper->SetColorMode(direct ? VTK_COLOR_MODE_DIRECT_SCALARS : VTK_COLOR_MODE_MAP_SCALARS);
      mapper->SetLookupTable(colormap);
      mapper->UseLookupTableScalarRangeOn();
    }
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    applyMaterial(actor->GetProperty(), look, colours != nullptr);
    built.actors.push_back(actor);
  }
  if (look.scalarBar.value_or(false))
  {
    if (!look.scalars)
    {
      fail(path, "a scalar bar needs scalars to show");
    }
    built.scalarBar = vtkSmartPointer<vtkScalarBarActor>::New();
    built.scalarBar->SetLookupTable(colormap);
    built.scalarBar->SetTitle(describeScalars(*look.scalars).c_str());
    built.scalarBar->SetNumberOfLabels(5);
    built.scalarBar->SetLabelFormat("%-#.3g");
    built.scalarBar->SetMaximumWidthInPixels(90);
    built.scalarBar->GetTitleTextProperty()->SetFontSize(14);
  }
  return built;
}
}
