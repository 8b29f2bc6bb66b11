// The processes a batch runs its cases in, each in a process group of its own, so that a
// case that hangs is killed with whatever it started.
#ifndef LabChildProcess_h
#define LabChildProcess_h

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace lablight
{
/// One case to run: lablight's arguments, and the files its stdout and stderr go to.
struct CaseCommand
{
  std::string program;
  std::string backend; // the one it renders on, also named in the arguments
  std::vector<std::string> arguments;
  std::string out;
  std::string err;
};

class CaseProcess
{
public:
  virtual ~CaseProcess() = default;
  /// Starts the case; returns an error line, or empty.
  virtual std::string start(const CaseCommand& command) = 0;
  /// The case's wait status (as waitpid gives it) once it has ended, else nothing.
  virtual std::optional<int> poll() = 0;
  /// Kills the case's processes and waits for them; returns the wait status.
  virtual int kill() = 0;
};

/// A new lablight process for each case, its stdin from /dev/null.
class ChildProcess : public CaseProcess
{
public:
  std::string start(const CaseCommand& command) override;
  std::optional<int> poll() override;
  int kill() override;

private:
  pid_t Pid = -1;
};

/// Starts argv (argv[0] the program) in a new process group: stdin and stdout from and to
/// `stdio` (or /dev/null and `out` when it is negative), stderr into `err`. Returns the
/// process id, or -1 with the error line in `why`.
pid_t spawnInGroup(const std::vector<std::string>& argv, int stdio, const std::string& out, const std::string& err,
  std::string& why);

/// Kills the process group and waits for its leader; returns the wait status.
int killGroup(pid_t pid);
}

#endif
