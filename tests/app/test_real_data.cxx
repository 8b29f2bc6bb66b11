// Real scientific files this project did not write: mayavi2's example and test data, fetched
// from Debian by scripts/fetch-test-data (the fixture in tests/app/CMakeLists.txt). Each opens
// with its cell count, renders coloured by each of its arrays, and contours; its broken
// cube.stl fails in one line.
#include "LabDataActors.h"
#include "LabDataFiles.h"
#include "LabProcess.h"
#include "LabTestSupport.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDataSet.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace
{
const fs::path mayavi = fs::path(LABLIGHT_TEST_DATA) / "mayavi2/usr";
const fs::path examples = mayavi / "share/doc/mayavi2/examples/mayavi/data";
const fs::path tests = mayavi / "lib/python3/dist-packages/mayavi/tests/data";

labtest::Run render(std::vector<std::string> arguments)
{
  const std::string out = labtest::binaryPath("tests/out/real");
  fs::create_directories(out);
  arguments.insert(arguments.end(), { "--output", out + "/real.png", "--resolution", "160,120", "--backend", "egl" });
  return labtest::runLablight(arguments, { { "DISPLAY", std::nullopt } });
}

double deviationOfRender()
{
  return labtest::luminanceDeviation(labtest::readPng(labtest::binaryPath("tests/out/real/real.png")));
}

// The file's arrays as --scalars names them.
std::vector<std::string> arraysOf(vtkDataSet* data)
{
  std::vector<std::string> names;
  for (int i = 0; i < data->GetPointData()->GetNumberOfArrays(); ++i)
  {
    names.push_back(std::string("point:") + data->GetPointData()->GetArrayName(i));
  }
  for (int i = 0; i < data->GetCellData()->GetNumberOfArrays(); ++i)
  {
    names.push_back(std::string("cell:") + data->GetCellData()->GetArrayName(i));
  }
  return names;
}
}

TEST(RealData, EveryFileOpensWithItsCellsAndRendersByEachArray)
{
  ASSERT_TRUE(fs::is_directory(examples)) << "scripts/fetch-test-data " << LABLIGHT_TEST_DATA;
  // The counts, and the arrays, as VTK's readers give them.
  for (const auto& [file, cells, arrays] :
    std::vector<std::tuple<fs::path, vtkIdType, size_t>>{ { examples / "heart.vtk", 10571, 1 },
      { examples / "heart.vti", 10571, 1 }, { examples / "fire_ug.vtu", 10462, 6 }, { tests / "cube.vti", 8, 1 },
      { tests / "pyramid.ply", 6, 0 }, { tests / "polyEx.vtk", 6, 3 }, { tests / "uGridEx.vtk", 12, 2 },
      { tests / "RectGrid2.vtk", 14720, 2 }, { tests / "SampleStructGrid.vtk", 21489, 2 },
      { tests / "fieldfile.vtk", 3, 3 }, { tests / "texThres2.vtk", 127, 1 }, { tests / "pyramid_ug.vtu", 1, 3 } })
  {
    SCOPED_TRACE(file.string());
    const std::vector<vtkSmartPointer<vtkDataSet>> blocks = lablight::readDataFile(file.string());
    ASSERT_EQ(blocks.size(), 1u);
    EXPECT_EQ(blocks[0]->GetNumberOfCells(), cells);
    const std::vector<std::string> names = arraysOf(blocks[0]);
    EXPECT_EQ(names.size(), arrays);
    labtest::Run run = render({ file.string() });
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_GT(deviationOfRender(), 2.0) << "non-blank";
    for (const std::string& name : names)
    {
      run = render({ file.string(), "--scalars", name, "--scalar-bar" });
      EXPECT_EQ(run.exitCode, 0) << name << ": " << run.err;
      EXPECT_EQ(run.err, "") << name;
      EXPECT_GT(deviationOfRender(), 2.0) << name;
    }
  }
}

TEST(RealData, IsosurfacesOfImageAndUnstructuredData)
{
  ASSERT_TRUE(fs::is_directory(examples)) << "scripts/fetch-test-data " << LABLIGHT_TEST_DATA;
  for (const auto& [file, value, colour] : std::vector<std::tuple<fs::path, std::string, std::string>>{
         { examples / "heart.vti", "120", "scalars" }, { examples / "fire_ug.vtu", "500", "uvw:magnitude" } })
  {
    SCOPED_TRACE(file.string());
    lablight::DataLook look;
    look.iso = std::vector<double>{ std::stod(value) };
    look.scalars = lablight::parseScalars(colour);
    const lablight::DataActors built = lablight::dataActors(file.string(), lablight::readDataFile(file.string()), look);
    ASSERT_EQ(built.actors.size(), 1u);
    EXPECT_GT(vtkPolyData::SafeDownCast(built.actors[0]->GetMapper()->GetInput())->GetNumberOfCells(), 100);
    const labtest::Run run = render({ file.string(), "--iso", value, "--scalars", colour });
    EXPECT_EQ(run.exitCode, 0) << run.err;
    // What is drawn, not its luminance: the heart's dark purple is near the background's.
    EXPECT_GT(labtest::drawnShare(labtest::readPng(labtest::binaryPath("tests/out/real/real.png"))), 0.02);
  }
}

TEST(RealData, ItsBrokenSTLFailsInOneLine)
{
  const std::string cube = (examples / "cube.stl").string();
  ASSERT_TRUE(fs::exists(cube)) << "scripts/fetch-test-data " << LABLIGHT_TEST_DATA;
  const labtest::Run run = render({ cube });
  EXPECT_EQ(run.exitCode, 1);
  // It is a Python string holding an ASCII STL: it begins with "cube_stl = \"\"\"solid cube".
  EXPECT_EQ(run.err,
    "lablight: " + cube +
      ": neither ASCII (which begins with 'solid') nor binary: its header declares 540024952 triangles, the file "
      "holds 31\n");
}
