// libFuzzer target: glTF files, vtkLabSceneImporter on the fuzzed bytes written to a .gltf file
// (VTK's document loader, then the lab's materials, tangent signs and lights). An error
// message is the expected answer to a bad file; a crash or a sanitizer report is a finding.
#include "LabFuzzFiles.h"
#include "vtkLabSceneImporter.h"

#include <vtkNew.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::filesystem::path file = labfuzz::writeFile("fuzz.gltf", labfuzz::bytesOf(data, size));
  vtkNew<vtkLabSceneImporter> importer;
  importer->SetFileName(file.string().c_str());
  importer->Update();
  return 0;
}
