// Whether each of the lab's shader replacements found the text of VTK's it replaces: a
// replacement knows that text, and the text of VTK's that says a shader has the feature at
// all, so that a VTK which writes its code otherwise is a miss, not a silent loss.
#ifndef LabReplacementChecks_h
#define LabReplacementChecks_h

#include <map>
#include <string>
#include <vector>

namespace lablight
{
/// A piece of VTK's finished fragment shader and what the lab puts in its place.
struct Replacement
{
  std::string feature; // what is lost where VTK's text is missing, e.g. "edge colours"
  std::string signal;  // VTK's text in every shader with that feature; empty: every shader
  std::string vtkText; // VTK's text that is replaced
  std::string code;    // what goes in its place

  bool operator==(const Replacement& o) const
  {
    return feature == o.feature && signal == o.signal && vtkText == o.vtkText && code == o.code;
  }
};

/// Checks a shader after the replacements: a replacement whose signal is in `source` (or that
/// has none) and whose code is not missed. Each is counted (replacementCounts); the first miss
/// of a feature in the process is a vtkGenericWarning naming the feature and VTK's text.
void checkReplacements(const std::string& source, const std::vector<Replacement>& replacements);

/// The replacements as they read in a compiled program's source: VTK's shader cache (9.1 to
/// 9.3) renames gl_FragData[i] to fragOutputi, and VSOut to GSOut where a geometry shader is.
std::vector<Replacement> asCompiled(std::vector<Replacement> replacements, bool geometryShader);

struct ReplacementCount
{
  int matched = 0;
  int missed = 0;
};
/// Each feature's replacements checked so far in this process (for the tests).
std::map<std::string, ReplacementCount> replacementCounts();
}

#endif
