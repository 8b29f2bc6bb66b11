// Every shader the conformance suite draws, on the VTK it is built with, with each of the
// lab's replacements checked: each feature's replacement found VTK's text in some shader and
// missed it in none (the suite's programs are linked into this one: CMakeLists.txt).
#include "LabReplacementChecks.h"
#include "LabShaderCode.h"

#include <gtest/gtest.h>

namespace
{
class EveryReplacementMatched : public testing::Environment
{
  void TearDown() override
  {
    const auto counts = lablight::replacementCounts();
    for (const std::string& feature : lablight::replacementFeatures())
    {
      const auto count = counts.find(feature);
      ASSERT_NE(count, counts.end()) << "no shader of the suite has " << feature;
      EXPECT_GT(count->second.matched, 0) << feature << ": VTK's text never found";
      EXPECT_EQ(count->second.missed, 0) << feature << ": VTK's text missing in a shader that needs it";
    }
  }
};
const testing::Environment* const everyReplacementMatched =
  testing::AddGlobalTestEnvironment(new EveryReplacementMatched);
}
