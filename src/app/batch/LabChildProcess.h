// One batch case's lablight process: in a process group of its own, so that a case that
// hangs is killed with whatever it started.
#ifndef LabChildProcess_h
#define LabChildProcess_h

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace lablight
{
class ChildProcess
{
public:
  /// Starts the program with these arguments (argv[0] included), its stdout and stderr
  /// into these files and stdin from /dev/null; returns an error line, or empty.
  std::string start(const std::vector<std::string>& argv, const std::string& out, const std::string& err);
  /// The wait status once the process has ended, else nothing.
  std::optional<int> poll();
  /// Kills the process group and waits for the process; returns its wait status.
  int kill();

private:
  pid_t Pid = -1;
};
}

#endif
