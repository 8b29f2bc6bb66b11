#include "LabReplacementChecks.h"

#include <vtkObject.h>
#include <vtkVersionMacros.h>

#include <mutex>

namespace lablight
{
namespace
{
std::mutex countsMutex;
std::map<std::string, ReplacementCount> counts;
}

void checkReplacements(const std::string& source, const std::vector<Replacement>& replacements)
{
  for (const Replacement& r : replacements)
  {
    if (!r.signal.empty() && source.find(r.signal) == std::string::npos)
    {
      continue; // the shader has no such feature
    }
    // The code the lab wrote: a VTK tag it ends with is kept for VTK, which replaces it.
    const bool matched = source.find(r.code.substr(0, r.code.find("//VTK::"))) != std::string::npos;
    bool first = false;
    {
      std::lock_guard<std::mutex> lock(countsMutex);
      ReplacementCount& count = counts[r.feature];
      (matched ? count.matched : count.missed)++;
      first = !matched && count.missed == 1;
    }
    if (first)
    {
      vtkGenericWarningMacro(<< "lab shading: VTK " VTK_VERSION " wrote no \"" << r.vtkText
                             << "\" in a shader that needs it: " << r.feature << " lost");
    }
  }
}

std::vector<Replacement> asCompiled(std::vector<Replacement> replacements, bool geometryShader)
{
  const auto rename = [](std::string& text, const std::string& from, const std::string& to)
  {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    {
      text.replace(at, from.size(), to);
    }
  };
  for (Replacement& r : replacements)
  {
    for (std::string* text : { &r.signal, &r.code })
    {
      for (int i = 0; i < 4; ++i)
      {
        rename(*text, "gl_FragData[" + std::to_string(i) + "]", "fragOutput" + std::to_string(i));
      }
      if (geometryShader)
      {
        rename(*text, "VSOut", "GSOut");
      }
    }
  }
  return replacements;
}

std::map<std::string, ReplacementCount> replacementCounts()
{
  std::lock_guard<std::mutex> lock(countsMutex);
  return counts;
}
}
