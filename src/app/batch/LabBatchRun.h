// Running a manifest's cases a few at a time, in batch workers or a process each.
#ifndef LabBatchRun_h
#define LabBatchRun_h

#include "LabManifest.h"

#include <optional>
#include <string>
#include <vector>

namespace lablight
{
struct BatchSettings
{
  std::string program;   // the lablight to run for each case
  std::string reportDir; // each case writes into REPORT/cases/NAME
  int jobs = 1;
  bool updateBaselines = false;
  std::string backend = "auto"; // for cases that name none
  bool quiet = false;           // no line per case on stdout
  bool processPerCase = false;  // a new process for each case, not workers (LabBatchWorker.h)
};

struct CaseResult
{
  std::string status; // pass, fail, error, crash, timeout; updated with --update-baselines
  std::string error;  // one line; empty when it passed
  std::optional<double> score;
  std::optional<double> threshold;
  double seconds = 0;
  std::string backend;
  // The case's images, relative to the report folder; empty where there is none.
  std::string baseline;
  std::string render;
  std::string difference;
};

/// Whether the case counts as passed (pass or updated).
bool passed(const CaseResult& result);

/// Runs every case; results in the manifest's order.
std::vector<CaseResult> runCases(const Manifest& manifest, const BatchSettings& settings);
}

#endif
