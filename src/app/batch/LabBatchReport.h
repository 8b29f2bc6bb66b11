// The three reports of a batch, written into its report folder (each atomically):
// report.json, junit.xml (for CI systems) and index.html (one page, failures first).
#ifndef LabBatchReport_h
#define LabBatchReport_h

#include "LabBatchRun.h"
#include "LabManifest.h"

#include <string>
#include <vector>

namespace lablight
{
struct BatchOutcome
{
  const Manifest& manifest;
  const std::vector<CaseResult>& results;
  double seconds; // the whole batch, wall time
};

/// Each returns the report's text.
std::string jsonReport(const BatchOutcome& outcome);
std::string junitReport(const BatchOutcome& outcome);
std::string htmlReport(const BatchOutcome& outcome);

/// The order cases are shown in: the failed ones first (crash, timeout, error, fail),
/// each group in the manifest's order.
std::vector<size_t> failuresFirst(const std::vector<CaseResult>& results);
}

#endif
