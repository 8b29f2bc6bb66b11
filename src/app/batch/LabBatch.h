// lablight --batch: a manifest's cases run and reported.
#ifndef LabBatch_h
#define LabBatch_h

#include "LabBatchRun.h"

#include <string>

namespace lablight
{
/// Runs the manifest's cases and writes the reports into settings.reportDir; returns the
/// exit code (0 every case passed, 4 any did not), or throws Error (a bad manifest, a
/// report folder that cannot be written).
int runBatch(const std::string& manifestPath, const BatchSettings& settings);
}

#endif
