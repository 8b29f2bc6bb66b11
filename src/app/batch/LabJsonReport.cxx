#include "LabBatchReport.h"

#include <nlohmann/json.hpp>

namespace lablight
{
std::string jsonReport(const BatchOutcome& outcome)
{
  nlohmann::json cases = nlohmann::json::array();
  nlohmann::json counts = nlohmann::json::object();
  for (const char* status : { "pass", "fail", "error", "crash", "timeout", "updated" })
  {
    counts[status] = 0;
  }
  for (size_t i = 0; i < outcome.results.size(); ++i)
  {
    const BatchCase& item = outcome.manifest.cases[i];
    const CaseResult& result = outcome.results[i];
    counts[result.status] = counts[result.status].get<int>() + 1;
    const auto optional = [](const std::optional<double>& value)
    { return value ? nlohmann::json(*value) : nlohmann::json(nullptr); };
    cases.push_back({ { "name", item.name }, { "status", result.status }, { "error", result.error },
      { "metric", item.metric }, { "score", optional(result.score) }, { "threshold", optional(result.threshold) },
      { "time", result.seconds }, { "backend", result.backend }, { "baseline", result.baseline },
      { "render", result.render }, { "difference", result.difference } });
  }
  const nlohmann::json report = { { "manifest", outcome.manifest.path }, { "cases", cases },
    { "summary", { { "cases", outcome.results.size() }, { "time", outcome.seconds }, { "counts", counts } } } };
  return report.dump(2) + "\n";
}
}
