// libFuzzer target: image decoding as an import meets it. The fuzzed bytes are the file an
// MTL names as map_Kd, map_Ks, map_d and norm of a textured triangle, imported with
// vtkLabOBJImporter, so whichever decoder the importer uses is the one fuzzed, and what
// the importer makes of the image (a normal map's tangents, a cut-out) with it.
#include "LabFuzzFiles.h"

#include <vtkLabOBJImporter.h>
#include <vtkNew.h>
#include <vtkObject.h>

namespace
{
const char* const triangle = "mtllib fuzz.mtl\n"
                             "v 0 0 0\nv 1 0 0\nv 1 1 0\n"
                             "vt 0 0\nvt 1 0\nvt 1 1\n"
                             "vn 0 0 1\n"
                             "usemtl textured\n"
                             "f 1/1/1 2/2/1 3/3/1\n";

// The name the map gets: by its first bytes, as an exporter would have named it, so that
// a decoder chosen by file extension sees its own kind of file.
std::string mapName(std::string_view bytes)
{
  if (bytes.substr(0, 4) == "\x89PNG")
  {
    return "fuzz.png";
  }
  if (bytes.substr(0, 2) == "\xFF\xD8")
  {
    return "fuzz.jpg";
  }
  if (bytes.substr(0, 2) == "BM")
  {
    return "fuzz.bmp";
  }
  return "fuzz.png";
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkObject::GlobalWarningDisplayOff(); // the readers' complaints are not findings
  labfuzz::writeFile("fuzz.obj", triangle);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view bytes = labfuzz::bytesOf(data, size);
  const std::string name = mapName(bytes);
  labfuzz::writeFile(name, bytes);
  labfuzz::writeFile("fuzz.mtl",
    "newmtl textured\nKd 1 1 1\nmap_Kd " + name + "\nmap_Ks " + name + "\nmap_d " + name + "\nnorm " + name + "\n");
  vtkNew<vtkLabOBJImporter> importer;
  importer->SetFileName((labfuzz::folder() / "fuzz.obj").c_str());
  importer->Update();
  return 0;
}
