// A batch worker seen from the batch: started at its first case, sent case after case,
// and replaced after a case that crashed it or was killed (LabBatchWorker.h).
#ifndef LabWorkerProcess_h
#define LabWorkerProcess_h

#include "LabChildProcess.h"

namespace lablight
{
class WorkerProcess : public CaseProcess
{
public:
  WorkerProcess() = default;
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;
  /// Closes the worker's input, so that it ends, and waits for it.
  ~WorkerProcess() override;

  /// Sends the case, to a new worker if there is none for its backend.
  std::string start(const CaseCommand& command) override;
  std::optional<int> poll() override;
  int kill() override;

private:
  void stop();

  pid_t Pid = -1;
  int Socket = -1; // the worker's stdin and the stdout it answers on
  std::string Backend;
  std::string Answer; // what came of the answer line so far
};
}

#endif
