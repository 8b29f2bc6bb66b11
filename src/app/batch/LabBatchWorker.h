// A batch worker: one lablight process that renders a batch's cases in turn, so that the
// process start, the render context and the compiled shaders are paid once, not per case.
// Each case still gets its own options, renderer, scene, stdout and stderr; a case that
// crashes or hangs takes only its worker with it, and the batch starts another.
#ifndef LabBatchWorker_h
#define LabBatchWorker_h

#include <functional>
#include <string>
#include <vector>

namespace lablight
{
/// The option that makes lablight a worker for this backend (lablight --batch-worker egl).
constexpr const char* batchWorkerOption = "--batch-worker";

/// One case as the batch sends it to a worker: a JSON line with the case's arguments (no
/// program name) and the files its stdout and stderr go to.
std::string workerRequest(const std::vector<std::string>& arguments, const std::string& out, const std::string& err);

/// Reads requests from stdin until it closes; runs each with `runCase`, its stdout and
/// stderr into the request's files, and answers "exit N" (runCase's exit code) on the
/// stdout the worker started with. Returns the exit code for the worker's end.
int serveCases(const std::function<int(const std::vector<std::string>&)>& runCase);
}

#endif
