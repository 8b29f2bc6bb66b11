#include "LabBatch.h"

#include "LabBatchReport.h"
#include "LabError.h"
#include "LabExitCode.h"
#include "LabHugePageMalloc.h"
#include "LabManifest.h"
#include "LabRender.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace lablight
{
int runBatch(const std::string& manifestPath, const BatchSettings& settings)
{
  const Manifest manifest = loadManifest(manifestPath);
  std::error_code error;
  fs::create_directories(settings.reportDir, error);
  if (error || !fs::is_directory(settings.reportDir, error))
  {
    throw Error(exitcode::badInput, settings.reportDir + ": cannot be made a folder");
  }
  askHugePagesForChildren(); // the workers' malloc, as a large input's restart would
  const auto start = std::chrono::steady_clock::now();
  const std::vector<CaseResult> results = runCases(manifest, settings);
  const BatchOutcome outcome{ manifest, results,
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() };
  const fs::path folder(settings.reportDir);
  for (const auto& [name, text] : { std::pair{ "report.json", jsonReport(outcome) },
         { "junit.xml", junitReport(outcome) }, { "index.html", htmlReport(outcome) } })
  {
    if (std::string why = writeFileAtomically((folder / name).string(), text); !why.empty())
    {
      throw Error(exitcode::badInput, why);
    }
  }
  const auto failed = std::count_if(results.begin(), results.end(), [](const CaseResult& r) { return !passed(r); });
  if (!settings.quiet)
  {
    std::cout << results.size() - failed << " of " << results.size()
              << " cases passed; report: " << (folder / "index.html").string() << std::endl;
  }
  return failed == 0 ? exitcode::done : exitcode::referenceMismatch;
}
}
