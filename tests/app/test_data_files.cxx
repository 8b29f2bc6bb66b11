// Data files through lablight: each format the tests write opens with the cells it holds
// and renders non-blank, coloured by its arrays; real files of Debian's assimp-testmodels do
// too; bad, truncated and lying files of each format are one line naming the file, exit 1.
#include "LabDataActors.h"
#include "LabDataFiles.h"
#include "LabError.h"
#include "LabProcess.h"
#include "LabTestSupport.h"
#include "vtkLabShading.h"

#include <vtkActor.h>
#include <vtkAppendFilter.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetWriter.h>
#include <vtkDoubleArray.h>
#include <vtkElevationFilter.h>
#include <vtkImageData.h>
#include <vtkImageDataToPointSet.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRTAnalyticSource.h>
#include <vtkRectilinearGrid.h>
#include <vtkSTLWriter.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>
#include <vtkSphereSource.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLMultiBlockDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLRectilinearGridWriter.h>
#include <vtkXMLStructuredGridWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
std::string folder()
{
  const std::string path = labtest::binaryPath("tests/out/data");
  fs::create_directories(path);
  return path;
}

// VTK's wavelet on 8x8x8 cells: the point array RTData.
vtkSmartPointer<vtkImageData> wavelet()
{
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(-4, 4, -4, 4, -4, 4);
  source->Update();
  return source->GetOutput();
}

// A sphere of 96 triangles with the point array Elevation and RGB colours.
vtkSmartPointer<vtkPolyData> sphere()
{
  vtkNew<vtkSphereSource> source;
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputConnection(source->GetOutputPort());
  elevation->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(elevation->GetOutput());
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("RGB");
  colours->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    colours->InsertNextTuple3(200, 100, static_cast<double>(i % 256));
  }
  data->GetPointData()->AddArray(colours);
  return data;
}

vtkSmartPointer<vtkRectilinearGrid> rectilinear(vtkImageData* image)
{
  auto grid = vtkSmartPointer<vtkRectilinearGrid>::New();
  grid->SetDimensions(image->GetDimensions());
  for (int axis = 0; axis < 3; ++axis)
  {
    vtkNew<vtkDoubleArray> coordinates;
    for (int i = 0; i < image->GetDimensions()[axis]; ++i)
    {
      coordinates->InsertNextValue(-4 + i * (1 + 0.1 * i)); // unevenly spaced
    }
    axis == 0     ? grid->SetXCoordinates(coordinates)
      : axis == 1 ? grid->SetYCoordinates(coordinates)
                  : grid->SetZCoordinates(coordinates);
  }
  grid->GetPointData()->ShallowCopy(image->GetPointData());
  return grid;
}

// One quadratic tetrahedron: its faces are curved, drawn subdivided.
vtkSmartPointer<vtkUnstructuredGrid> quadraticTetra()
{
  const double corners[10][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0.5, -0.1, 0 }, { 0.6, 0.6, 0 },
    { -0.1, 0.5, 0 }, { 0, -0.1, 0.5 }, { 0.6, 0, 0.6 }, { 0, 0.6, 0.6 } };
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> values;
  values->SetName("T");
  vtkIdType ids[10];
  for (int i = 0; i < 10; ++i)
  {
    ids[i] = points->InsertNextPoint(corners[i]);
    values->InsertNextValue(i);
  }
  grid->SetPoints(points);
  grid->InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids);
  grid->GetPointData()->AddArray(values);
  return grid;
}

template <class Writer>
std::string write(const std::string& name, vtkDataObject* data, bool binary = false)
{
  const std::string path = folder() + "/" + name;
  vtkNew<Writer> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  if constexpr (std::is_base_of_v<vtkDataWriter, Writer> || std::is_same_v<Writer, vtkSTLWriter> ||
    std::is_same_v<Writer, vtkPLYWriter>)
  {
    binary ? writer->SetFileTypeToBinary() : writer->SetFileTypeToASCII();
  }
  EXPECT_EQ(writer->Write(), 1) << path;
  return path;
}

struct Written
{
  std::string path;
  vtkIdType cells; // in all its blocks
  std::string scalars;
};

// Every format, as VTK writes it.
std::vector<Written> everyFormat()
{
  vtkSmartPointer<vtkImageData> image = wavelet();
  vtkSmartPointer<vtkPolyData> ball = sphere();
  vtkNew<vtkAppendFilter> unstructured;
  unstructured->AddInputData(image);
  unstructured->Update();
  vtkNew<vtkImageDataToPointSet> structured;
  structured->SetInputData(image);
  structured->Update();
  vtkSmartPointer<vtkRectilinearGrid> grid = rectilinear(image);
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(2);
  blocks->SetBlock(0, ball);
  blocks->SetBlock(1, image);
  std::vector<Written> files{
    { write<vtkXMLPolyDataWriter>("sphere.vtp", ball), 96, "Elevation" },
    { write<vtkXMLUnstructuredGridWriter>("wavelet.vtu", unstructured->GetOutput()), 512, "RTData" },
    { write<vtkXMLStructuredGridWriter>("wavelet.vts", structured->GetOutput()), 512, "RTData" },
    { write<vtkXMLRectilinearGridWriter>("wavelet.vtr", grid), 512, "RTData" },
    { write<vtkXMLImageDataWriter>("wavelet.vti", image), 512, "RTData" },
    { write<vtkXMLMultiBlockDataWriter>("blocks.vtm", blocks), 96 + 512, "RTData" },
    { write<vtkDataSetWriter>("sphere.vtk", ball, true), 96, "Elevation" },
    { write<vtkDataSetWriter>("wavelet-unstructured.vtk", unstructured->GetOutput()), 512, "RTData" },
    { write<vtkDataSetWriter>("wavelet-structured.vtk", structured->GetOutput(), true), 512, "RTData" },
    { write<vtkDataSetWriter>("wavelet-rectilinear.vtk", grid), 512, "RTData" },
    { write<vtkDataSetWriter>("wavelet-image.vtk", image, true), 512, "RTData" },
    { write<vtkSTLWriter>("sphere.stl", ball, true), 96, "" },
    { write<vtkSTLWriter>("sphere-ascii.stl", ball), 96, "" },
    { write<vtkXMLUnstructuredGridWriter>("quadratic.vtu", quadraticTetra()), 1, "T" },
  };
  vtkNew<vtkPLYWriter> ply; // with its colours: the writer takes them from a named array
  ply->SetArrayName("RGB");
  ply->SetFileName((folder() + "/sphere.ply").c_str());
  ply->SetInputData(ball);
  ply->SetFileTypeToBinary();
  EXPECT_EQ(ply->Write(), 1);
  files.push_back({ folder() + "/sphere.ply", 96, "" });
  return files;
}

labtest::Run render(std::vector<std::string> arguments, const std::string& image = "data.png", bool vtkLeaks = false)
{
  arguments.insert(
    arguments.end(), { "--output", folder() + "/" + image, "--resolution", "160,120", "--backend", "egl" });
  // vtkLeaks: VTK 9.1's readers leak what they had allocated when an allocation fails (the
  // legacy reader's array, for one); under the sanitizers that is not what is tested.
  if (vtkLeaks)
  {
    return labtest::runLablight(arguments, { { "DISPLAY", std::nullopt }, { "LSAN_OPTIONS", "detect_leaks=0" } });
  }
  return labtest::runLablight(arguments, { { "DISPLAY", std::nullopt } });
}

// The error line is exactly one, naming the file.
// (Lines of the sanitizers' own, "==PID==WARNING: AddressSanitizer failed to allocate",
// are the sanitizer build's, not lablight's.)
void expectOneLine(const labtest::Run& run, const std::string& path)
{
  std::string err;
  std::istringstream lines(run.err);
  for (std::string line; std::getline(lines, line);)
  {
    err += line.rfind("==", 0) == 0 ? "" : line + "\n";
  }
  EXPECT_EQ(run.exitCode, 1) << path << ": " << run.err;
  EXPECT_EQ(err.rfind("lablight: " + path + ": ", 0), 0u) << run.err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << run.err;
}

std::string readAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

vtkIdType drawnCells(const lablight::DataActors& built)
{
  vtkIdType cells = 0;
  for (vtkActor* actor : built.actors)
  {
    cells += vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())->GetNumberOfCells();
  }
  return cells;
}
}

TEST(DataFiles, EveryFormatOpensWithItsCells)
{
  for (const Written& file : everyFormat())
  {
    SCOPED_TRACE(file.path);
    std::vector<vtkSmartPointer<vtkDataSet>> blocks = lablight::readDataFile(file.path);
    vtkIdType cells = 0;
    for (vtkDataSet* block : blocks)
    {
      cells += block->GetNumberOfCells();
    }
    EXPECT_EQ(cells, file.cells);
    const lablight::DataActors built = lablight::dataActors(file.path, blocks, {});
    EXPECT_GT(drawnCells(built), 0);
  }
}

TEST(DataFiles, OuterSurfacesAndQuadraticCells)
{
  const std::string image = write<vtkXMLImageDataWriter>("surface.vti", wavelet());
  EXPECT_EQ(drawnCells(lablight::dataActors(image, lablight::readDataFile(image), {})), 6 * 8 * 8)
    << "the six faces of the 8x8x8 block, not its 512 cells";
  const std::string tetra = write<vtkXMLUnstructuredGridWriter>("tetra.vtu", quadraticTetra());
  EXPECT_GT(drawnCells(lablight::dataActors(tetra, lablight::readDataFile(tetra), {})), 4 * 4)
    << "each curved face subdivided";
}

TEST(DataFiles, EveryFormatRendersColouredByItsArrays)
{
  for (const Written& file : everyFormat())
  {
    std::vector<std::string> arguments{ file.path };
    if (!file.scalars.empty())
    {
      arguments.insert(arguments.end(), { "--scalars", file.scalars });
    }
    const labtest::Run run = render(arguments);
    ASSERT_EQ(run.exitCode, 0) << file.path << ": " << run.err;
    EXPECT_EQ(run.err, "");
    const labtest::Image image = labtest::readPng(folder() + "/data.png");
    EXPECT_GT(labtest::luminanceDeviation(image), 5.0) << file.path << " renders non-blank";
  }
}

TEST(DataFiles, ColoursComeFromTheArrayThroughTheColormap)
{
  const std::string path = write<vtkXMLPolyDataWriter>("colours.vtp", sphere());
  const auto colourful = [](const labtest::Image& image)
  {
    int most = 0; // the largest spread of one pixel's channels: 0 for grey
    for (size_t p = 0; p + 2 < image.rgb.size(); p += 3)
    {
      most = std::max(most,
        std::max({ image.rgb[p], image.rgb[p + 1], image.rgb[p + 2] }) -
          std::min({ image.rgb[p], image.rgb[p + 1], image.rgb[p + 2] }));
    }
    return most;
  };
  ASSERT_EQ(render({ path, "--scalars", "Elevation", "--colormap", "grayscale" }).exitCode, 0);
  EXPECT_LE(colourful(labtest::readPng(folder() + "/data.png")), 12) << "grayscale under near-white lights";
  ASSERT_EQ(render({ path, "--scalars", "Elevation", "--colormap", "inferno" }).exitCode, 0);
  EXPECT_GT(colourful(labtest::readPng(folder() + "/data.png")), 100) << "inferno's reds and purples";
  ASSERT_EQ(render({ path, "--scalars", "RGB" }).exitCode, 0) << "RGB colours used as they are";
  ASSERT_EQ(render({ path, "--scalars", "point:Normals:2", "--scalar-bar" }).exitCode, 0);
  ASSERT_EQ(render({ path, "--scalars", "Normals:magnitude", "--range", "0,2" }).exitCode, 0);
}

TEST(DataFiles, AnUnknownArrayListsTheFilesArrays)
{
  const std::string path = write<vtkXMLPolyDataWriter>("arrays.vtp", sphere());
  labtest::Run run = render({ path, "--scalars", "pressure" });
  expectOneLine(run, path);
  EXPECT_EQ(run.err,
    "lablight: " + path + ": no array 'pressure' (point arrays: Normals, Elevation, RGB; cell arrays: none)\n");
  run = render({ path, "--scalars", "cell:Elevation" });
  expectOneLine(run, path);
  EXPECT_NE(run.err.find("no array 'cell:Elevation'"), std::string::npos) << run.err;
  run = render({ path, "--scalars", "Normals:3" });
  EXPECT_EQ(run.err, "lablight: " + path + ": array 'Normals' has 3 components; component 3 is beyond them\n");
  EXPECT_EQ(render({ path, "--colormap", "jet" }).exitCode, 2);
}

TEST(DataFiles, TruncatedAndGarbledFilesAreOneLineAndExitOne)
{
  for (const Written& file : everyFormat())
  {
    if (fs::path(file.path).extension() == ".vtm")
    {
      continue; // its blocks are files of their own; cut below
    }
    const std::string text = readAll(file.path);
    const std::string stem = fs::path(file.path).stem().string();
    const std::string extension = fs::path(file.path).extension().string();
    const std::string cut = folder() + "/cut-" + stem + extension;
    writeText(cut, text.substr(0, text.size() / 2));
    expectOneLine(render({ cut }), cut);
    const std::string garbled = folder() + "/garbled-" + stem + extension;
    writeText(garbled, std::string(text.size() / 3, '\x07') + "\xff\xfe garbage");
    expectOneLine(render({ garbled }), garbled);
    const std::string empty = folder() + "/empty-" + stem + extension;
    writeText(empty, "");
    expectOneLine(render({ empty }), empty);
  }
  const std::string multiblock = folder() + "/missing-block.vtm";
  writeText(multiblock,
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\">\n<vtkMultiBlockDataSet>\n"
    "<DataSet index=\"0\" file=\"nowhere/none.vtp\"/>\n</vtkMultiBlockDataSet>\n</VTKFile>\n");
  expectOneLine(render({ multiblock }), multiblock);
}

TEST(DataFiles, HugeDeclaredSizesFailFastInOneLine)
{
  const std::string legacy = folder() + "/huge.vtk";
  writeText(legacy, "# vtk DataFile Version 3.0\nhuge\nASCII\nDATASET POLYDATA\nPOINTS 4000000000000 float\n0 0 0\n");
  expectOneLine(render({ legacy }, "data.png", true), legacy);
  const std::string ply = folder() + "/huge.ply";
  writeText(ply,
    "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000000\nproperty float x\n"
    "element face 4000000000\nproperty list uchar int vertex_indices\nend_header\nabcd");
  expectOneLine(render({ ply }, "data.png", true), ply);
  std::string stl(84, '\0');
  stl[80] = stl[81] = stl[82] = stl[83] = '\xff'; // 4294967295 triangles
  const std::string binary = folder() + "/huge.stl";
  writeText(binary, stl + std::string(50, '\0'));
  expectOneLine(render({ binary }, "data.png", true), binary);
  vtkNew<vtkAppendFilter> unstructured;
  unstructured->AddInputData(wavelet());
  unstructured->Update();
  std::string vtu = readAll(write<vtkXMLUnstructuredGridWriter>("big.vtu", unstructured->GetOutput()));
  const size_t at = vtu.find("NumberOfPoints=\"729\"");
  ASSERT_NE(at, std::string::npos);
  vtu.replace(at, std::string("NumberOfPoints=\"729\"").size(), "NumberOfPoints=\"4000000000000\"");
  const std::string xml = folder() + "/huge.vtu";
  writeText(xml, vtu);
  expectOneLine(render({ xml }, "data.png", true), xml);
}

TEST(DataFiles, SceneDataObjectsHaveTheLookKeys)
{
  write<vtkXMLImageDataWriter>("scene-wavelet.vti", wavelet());
  const std::string scene = folder() + "/data-scene.json";
  writeText(scene, R"({"objects": [{"data": "scene-wavelet.vti", "position": [1, 0, 0], "scalars": "RTData",
    "colormap": "cool-warm", "range": [40, 260], "scalar_bar": true, "iso": [150],
    "representation": "surface-with-edges", "material": {"Ks": [0.2, 0.2, 0.2], "Ns": 64, "emission": [0.1, 0, 0]}}]})");
  const labtest::Run run = render({ scene });
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_GT(labtest::luminanceDeviation(labtest::readPng(folder() + "/data.png")), 5.0);
  writeText(scene, R"({"objects": [{"data": "scene-wavelet.vti", "colormap": "jet"}]})");
  EXPECT_EQ(render({ scene }).err,
    "lablight: " + scene +
      ": objects[0].colormap: unknown value 'jet' (expected viridis, inferno, cool-warm, grayscale, rainbow)\n");
}

// Float colours (0 to 1) are the lab's to scale: VTK 9.1's reader casts them to bytes unscaled,
// 9.3's to 0. Channels in any order, ASCII and binary, after another element.
TEST(DataFiles, PlyFloatColoursAreScaledToBytes)
{
  const std::string header = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                             "property float blue\nproperty float red\nproperty double green\nproperty float alpha\n"
                             "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string ascii = folder() + "/float-colours-ascii.ply";
  writeText(ascii, "ply\nformat ascii 1.0\n" + header +
      "0 0 0 1 0 0.5 1\n1 0 0 0 1 0.25 0.5\n0 1 0 0.2 0.4 0.6 0.8\n3 0 1 2\n");
  std::string body;
  const auto put = [&body](auto value) { body.append(reinterpret_cast<const char*>(&value), sizeof value); };
  for (const auto& v : std::vector<std::array<double, 7>>{
         { 0, 0, 0, 1, 0, 0.5, 1 }, { 1, 0, 0, 0, 1, 0.25, 0.5 }, { 0, 1, 0, 0.2, 0.4, 0.6, 0.8 } })
  {
    for (int i = 0; i < 5; ++i)
    {
      put(float(v[i]));
    }
    put(v[5]); // green: double
    put(float(v[6]));
  }
  put(static_cast<unsigned char>(3));
  for (int i : { 0, 1, 2 })
  {
    put(i);
  }
  const std::string binary = folder() + "/float-colours-binary.ply";
  writeText(binary, "ply\nformat binary_little_endian 1.0\n" + header + body);
  for (const std::string& path : { ascii, binary })
  {
    SCOPED_TRACE(path);
    const auto blocks = lablight::readDataFile(path);
    ASSERT_EQ(blocks.size(), 1u);
    vtkDataArray* colours = blocks[0]->GetPointData()->GetScalars();
    ASSERT_NE(colours, nullptr);
    ASSERT_EQ(colours->GetNumberOfComponents(), 4);
    const std::vector<std::array<double, 4>> rgba{ { 0, 128, 255, 255 }, { 255, 64, 0, 128 }, { 102, 153, 51, 204 } };
    for (int i = 0; i < 3; ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        EXPECT_EQ(colours->GetComponent(i, c), rgba[i][c]) << "vertex " << i << ", channel " << c;
      }
    }
  }
  // assimp-testmodels' float-color.ply: a blue, opaque triangle.
  const auto blocks = lablight::readDataFile("/usr/share/assimp/models/PLY/float-color.ply");
  ASSERT_EQ(blocks.size(), 1u);
  vtkDataArray* colours = blocks[0]->GetPointData()->GetScalars();
  ASSERT_NE(colours, nullptr);
  for (int c = 0; c < 4; ++c)
  {
    EXPECT_EQ(colours->GetComponent(2, c), (std::array<double, 4>{ 0, 0, 255, 255 })[c]);
  }
}

// Real files that this project did not write: Debian's assimp-testmodels (packages.txt).
TEST(DataFiles, RealFilesOpenWithTheirCells)
{
  const fs::path corpus = "/usr/share/assimp/models";
  ASSERT_TRUE(fs::is_directory(corpus / "STL")) << "install assimp-testmodels (packages.txt)";
  for (const auto& [file, cells] :
    std::vector<std::pair<std::string, vtkIdType>>{ { "STL/Spider_binary.stl", 1312 }, { "STL/Spider_ascii.stl", 1312 },
      { "STL/Wuson.stl", 3732 }, { "STL/sphereWithHole.stl", 285 }, { "PLY/Wuson.ply", 3732 }, { "PLY/cube.ply", 6 },
      { "PLY/cube_binary.ply", 12 }, { "PLY/float-color.ply", 1 } })
  {
    const std::string path = (corpus / file).string();
    SCOPED_TRACE(path);
    vtkIdType read = 0;
    for (vtkDataSet* block : lablight::readDataFile(path))
    {
      read += block->GetNumberOfCells();
    }
    EXPECT_EQ(read, cells);
    const labtest::Run run = render({ path });
    EXPECT_EQ(run.exitCode, 0) << run.err;
    // What is drawn, not its luminance: float-color.ply's blue triangle, seen from above the
    // front, is about as bright as the background.
    EXPECT_GT(labtest::drawnShare(labtest::readPng(folder() + "/data.png")), 0.02);
  }
  // Its pond.0.ply, 70051 vertices and no faces, is 69 bytes shorter than its header declares
  // in assimp-testmodels 5.2 (bookworm; VTK reads past the end), whole in 5.4 (trixie).
  const std::string pond = (corpus / "PLY/pond.0.ply").string();
  const bool truncated = fs::file_size(pond) == 2171788;
  ASSERT_TRUE(truncated || fs::file_size(pond) == 2171857) << "another pond.0.ply: check it by hand";
  const labtest::Run run = render({ pond });
  expectOneLine(run, pond);
  if (truncated)
  {
    EXPECT_NE(run.err.find("the body ends before the 70051 'vertex'"), std::string::npos) << run.err;
  }
  else
  {
    EXPECT_EQ(run.err, "lablight: " + pond + ": no cells to draw\n");
  }
}

TEST(DataFiles, OtherToolsScenesImportUnderTheLabShading)
{
  const fs::path corpus = "/usr/share/assimp/models";
  for (const std::string file : { "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
         "glTF2/BoxTextured-glTF/BoxTextured.gltf", "3DS/fels.3ds", "WRL/Wuson.wrl" })
  {
    const std::string path = (corpus / file).string();
    const labtest::Run run = render({ path });
    EXPECT_EQ(run.exitCode, 0) << path << ": " << run.err;
    EXPECT_GT(labtest::luminanceDeviation(labtest::readPng(folder() + "/data.png")), 2.0) << path;
  }
  const std::string bad = folder() + "/bad.glb";
  writeText(bad, "glTF\x02\0\0\0 not really");
  expectOneLine(render({ bad }), bad);
  const std::string badJson = folder() + "/bad.gltf";
  writeText(badJson, "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [");
  expectOneLine(render({ badJson }), badJson);
}

// A square -1..1 at z = 0, facing the camera, in a glTF file: a point light 1 above its
// middle (range 10: VTK's attenuation 1 / (1 + d^2)) and the material given; the square's
// node moved along z.
std::string gltfSquare(const std::string& material, double z = 0)
{
  return R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "range": 10}]}},
    "scene": 0, "scenes": [{"nodes": [0, 1]}],
    "nodes": [{"mesh": 0, "translation": [0, 0, )" +
    std::to_string(z) + R"(]}, {"translation": [0, 0, 1], "extensions": {"KHR_lights_punctual": {"light": 0}}}],
    "materials": [)" +
    material + R"(],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
    "buffers": [{"byteLength": 108, "uri": "data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAACAPwAAgD8AAAAAAACAvwAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAABAAIAAAACAAMA"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 48},
      {"buffer": 0, "byteOffset": 96, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
      {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
      {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
}

// A white matte square -1..1 at z = 0 in a VRML file, after its lights.
std::string vrmlSquare(const std::string& lights)
{
  return "#VRML V2.0 utf8\n" + lights +
    "\nShape { appearance Appearance { material Material { diffuseColor 1 1 1 specularColor 0 0 0 } }\n"
    "  geometry IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }"
    " coordIndex [ 0 1 2 3 -1 ] } }\n";
}

// The middle pixel of another tool's scene file (placed at z by a scene file) seen from 5
// in front, in 0..1; in the linear look unless the options say (a glTF file alone gets srgb).
glm::dvec3 middleOf(const std::string& name, const std::string& text, double z = 0,
  std::vector<std::string> options = { "--color-space", "linear" })
{
  const std::string file = folder() + "/" + name;
  writeText(file, text);
  const std::string scene = folder() + "/" + name + ".json";
  writeText(scene,
    R"({"version": 1, "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0]}, "objects": [{"model": ")" +
      file + R"(", "position": [0, 0, )" + std::to_string(z) + "]}]}");
  options.insert(options.begin(), { scene, "--anti-aliasing", "none" });
  const labtest::Run run = render(options, name + ".png");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  const labtest::Image image = labtest::readPng(folder() + "/" + name + ".png");
  const std::uint8_t* middle = image.at(image.width / 2, image.height / 2);
  return glm::dvec3(middle[0], middle[1], middle[2]) / 255.0;
}

void expectNear(const glm::dvec3& pixel, const glm::dvec3& expected)
{
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(255 * pixel[c], 255 * std::min(expected[c], 1.0), 2.0) << "channel " << c;
  }
}

TEST(DataFiles, AnImportedScenesOwnLightsLightIt)
{
  // (ambient 0.2, the light's share as the only one, + N.L 1) x colour x intensity x Kd 1.
  const std::string sun = "DirectionalLight { direction 0 0 -1 color 1 0.5 0.25 intensity 0.8 }";
  // (A VRML file gets the lab's linear look by default: only glTF alone gets srgb.)
  expectNear(middleOf("sun.wrl", vrmlSquare(sun), 0, {}), 1.2 * 0.8 * glm::dvec3(1, 0.5, 0.25));
  // Two lights share the lab's ambient: 0.1 each.
  expectNear(middleOf("suns.wrl", vrmlSquare(sun + "\n" + sun)), 2 * 1.1 * 0.8 * glm::dvec3(1, 0.5, 0.25));
  // Lights given replace the file's.
  expectNear(middleOf("sun.wrl", vrmlSquare(sun), 0, { "--light", "dir:0,0,-1:color=0.5,0.5,0.5", "--color-space", "linear" }),
    glm::dvec3(1.2 * 0.5));
  // glTF's point light at its node's origin, 1 above: attenuation 0.5 (VTK 9.1 alone puts it
  // 2 above); metallic 0 and roughness 1 are Ks 0.04 and Ns 1, whose specular term adds
  // 0.5 x 0.04 x 0.5 at the middle. The scene's placement moves the light with the square.
  const std::string dull =
    gltfSquare(R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0, "roughnessFactor": 1}})");
  const glm::dvec3 lit = glm::dvec3(1.2 * 0.5 + 0.5 * 0.04 * 0.5);
  expectNear(middleOf("dull.gltf", dull), lit);
  expectNear(middleOf("dull.gltf", dull, -1), lit);
  expectNear(middleOf("dull.gltf", dull, 0, { "--light", "point:0,0,1:att=1,0,1", "--color-space", "linear" }), lit);
  // The file's own node transform stays under the scene's placement: the square 2 below the
  // light, attenuation 0.2.
  const std::string lower =
    gltfSquare(R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0, "roughnessFactor": 1}})", -1);
  expectNear(middleOf("lower.gltf", lower), glm::dvec3(1.2 * 0.2 + 0.5 * 0.04 * 0.2));
}

TEST(DataFiles, GltfMaterialsBecomeTheLabs)
{
  // Metallic 1: Ks the base colour; roughness 0.5: Ns 30, N.H 1 at the middle; the emissive
  // factor is added after the light. Under a white light of 0.5 from the camera:
  // (1.2 x 0.5) x base + 0.5 x 0.5 x base + emission.
  const std::string metal = gltfSquare(R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1],
    "metallicFactor": 1, "roughnessFactor": 0.5}, "emissiveFactor": [0, 0, 0.3]})");
  expectNear(middleOf("metal.gltf", metal, 0, { "--light", "dir:0,0,-1:color=0.5,0.5,0.5", "--color-space", "linear" }),
    0.85 * glm::dvec3(1, 0.5, 0.25) + glm::dvec3(0, 0, 0.3));
}

// A glTF file alone gets the sRGB look, as glTF viewers show it: its factors stay linear
// (never decoded), the light's colour is decoded and the sum encoded.
TEST(DataFiles, AGltfSceneAloneGetsTheSRGBLookWithLinearFactors)
{
  const auto decode = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  const auto encode = [](double c) { return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1 / 2.4) - 0.055; };
  const std::string metal = gltfSquare(R"({"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.1, 0.05, 1],
    "metallicFactor": 1, "roughnessFactor": 0.5}, "emissiveFactor": [0, 0, 0.03]})");
  const double light = decode(0.5);
  const glm::dvec3 linear = (1.2 * light + 0.5 * light) * glm::dvec3(0.2, 0.1, 0.05) + glm::dvec3(0, 0, 0.03);
  const glm::dvec3 expected(encode(linear.x), encode(linear.y), encode(linear.z));
  expectNear(middleOf("srgb.gltf", metal, 0, { "--light", "dir:0,0,-1:color=0.5,0.5,0.5" }), expected);
  // The linear look, the lab's own, uses every value as written.
  expectNear(middleOf("srgb.gltf", metal, 0, { "--light", "dir:0,0,-1:color=0.5,0.5,0.5", "--color-space", "linear" }),
    0.85 * glm::dvec3(0.2, 0.1, 0.05) + glm::dvec3(0, 0, 0.03));
}

TEST(DataFiles, TheLookSetsTheMaterialRepresentationAndColourMapping)
{
  const std::string path = write<vtkXMLPolyDataWriter>("look.vtp", sphere());
  lablight::DataLook look;
  look.representation = lablight::Representation::SurfaceWithEdges;
  look.pointSize = 4;
  look.lineWidth = 3;
  look.opacity = 0.5;
  look.material = lablight::MaterialSpec{ lablight::Vec3{ 0.2, 0.4, 0.6 }, lablight::Vec3{ 0.1, 0.2, 0.3 }, 200.0,
    lablight::Vec3{ 0.05, 0.1, 0.15 } };
  lablight::DataActors built = lablight::dataActors(path, lablight::readDataFile(path), look);
  ASSERT_EQ(built.actors.size(), 1u);
  vtkProperty* property = built.actors[0]->GetProperty();
  EXPECT_TRUE(property->GetEdgeVisibility());
  EXPECT_EQ(property->GetRepresentation(), VTK_SURFACE);
  EXPECT_EQ(property->GetPointSize(), 4);
  EXPECT_EQ(property->GetLineWidth(), 3);
  EXPECT_EQ(property->GetOpacity(), 0.5);
  EXPECT_EQ(property->GetDiffuseColor()[2], 0.6) << "no scalars: the material's Kd";
  EXPECT_EQ(property->GetSpecular(), 1);
  EXPECT_EQ(property->GetSpecularColor()[1], 0.2);
  EXPECT_EQ(vtkLabShading::GetShininess(property), 200) << "Ns above VTK's 128";
  double ke[3];
  vtkLabShading::GetEmission(property, ke);
  EXPECT_EQ(ke[2], 0.15) << "the material's emission, Ke";
  EXPECT_FALSE(built.actors[0]->GetMapper()->GetScalarVisibility());
  EXPECT_FALSE(built.scalarBar);

  look = {};
  look.scalars = lablight::parseScalars("Elevation");
  look.nanColour = lablight::Vec3{ 1, 0, 1 };
  look.scalarBar = true;
  built = lablight::dataActors(path, lablight::readDataFile(path), look);
  vtkMapper* mapper = built.actors[0]->GetMapper();
  EXPECT_TRUE(mapper->GetScalarVisibility());
  EXPECT_EQ(mapper->GetScalarMode(), VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  EXPECT_EQ(std::string(mapper->GetArrayName()), "Elevation");
  EXPECT_EQ(mapper->GetColorMode(), VTK_COLOR_MODE_MAP_SCALARS);
  EXPECT_EQ(built.actors[0]->GetProperty()->GetDiffuseColor()[0], 1) << "the mapped colour is Kd";
  const double* range = mapper->GetLookupTable()->GetRange();
  EXPECT_NEAR(range[0], 0.0, 1e-6) << "the data's range";
  EXPECT_NEAR(range[1], 0.5, 1e-6);
  double nan[3];
  mapper->GetLookupTable()->GetColor(std::nan(""), nan);
  EXPECT_EQ(nan[0], 1);
  EXPECT_EQ(nan[1], 0);
  ASSERT_TRUE(built.scalarBar);
  EXPECT_EQ(std::string(built.scalarBar->GetTitle()), "Elevation");

  look.scalars = lablight::parseScalars("RGB");
  built = lablight::dataActors(path, lablight::readDataFile(path), look); // the actors own the mappers
  mapper = built.actors[0]->GetMapper();
  EXPECT_EQ(mapper->GetColorMode(), VTK_COLOR_MODE_DIRECT_SCALARS) << "unsigned char RGB used as it is";
  look.scalars = lablight::parseScalars("RGB:1");
  built = lablight::dataActors(path, lablight::readDataFile(path), look);
  mapper = built.actors[0]->GetMapper();
  EXPECT_EQ(mapper->GetColorMode(), VTK_COLOR_MODE_MAP_SCALARS) << "one component of it is mapped";
  EXPECT_EQ(mapper->GetLookupTable()->GetVectorComponent(), 1);
}

TEST(DataFiles, CellArraysColourCells)
{
  vtkSmartPointer<vtkPolyData> ball = sphere();
  vtkNew<vtkDoubleArray> area;
  area->SetName("Elevation"); // a cell array of the point array's name: cell: picks it
  for (vtkIdType i = 0; i < ball->GetNumberOfCells(); ++i)
  {
    area->InsertNextValue(i);
  }
  ball->GetCellData()->AddArray(area);
  const std::string path = write<vtkXMLPolyDataWriter>("cells.vtp", ball);
  lablight::DataLook look;
  look.scalars = lablight::parseScalars("cell:Elevation");
  lablight::DataActors built = lablight::dataActors(path, lablight::readDataFile(path), look);
  vtkMapper* mapper = built.actors[0]->GetMapper();
  EXPECT_EQ(mapper->GetScalarMode(), VTK_SCALAR_MODE_USE_CELL_FIELD_DATA);
  EXPECT_EQ(mapper->GetLookupTable()->GetRange()[1], 95);
  look.scalars = lablight::parseScalars("Elevation");
  built = lablight::dataActors(path, lablight::readDataFile(path), look);
  mapper = built.actors[0]->GetMapper();
  EXPECT_EQ(mapper->GetScalarMode(), VTK_SCALAR_MODE_USE_POINT_FIELD_DATA) << "point data first";
  const labtest::Run run = render({ path, "--scalars", "cell:Elevation", "--colormap", "cool-warm" });
  EXPECT_EQ(run.exitCode, 0) << run.err;
}
