// libFuzzer target: scene files, lablight::loadScene (nlohmann-json and every key's check),
// on the fuzzed bytes written to a .json file. A lablight::Error of bad input is the expected
// answer to a bad file; any other exception escaping loadScene is a finding (libFuzzer reports it).
#include "LabError.h"
#include "LabExitCode.h"
#include "LabFuzzFiles.h"
#include "LabScene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::filesystem::path file = labfuzz::writeFile("fuzz.json", labfuzz::bytesOf(data, size));
  try
  {
    lablight::loadScene(file.string());
  }
  catch (const lablight::Error& error)
  {
    if (error.code != lablight::exitcode::badInput)
    {
      std::abort(); // a scene file's mistake is bad input, nothing else
    }
  }
  return 0;
}
