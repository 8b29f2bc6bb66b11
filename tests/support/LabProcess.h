// Running the lablight program from a test, with a changed environment.
#ifndef LabProcess_h
#define LabProcess_h

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace labtest
{
struct Run
{
  int exitCode = -1; // -1 when the program died of a signal
  std::string err;   // what it printed on stderr
  std::string out;   // and on stdout
};

/// Runs build/bin/lablight with these arguments; `environment` sets variables, and a
/// variable mapped to nothing is removed (DISPLAY, say).
Run runLablight(
  const std::vector<std::string>& arguments, const std::map<std::string, std::optional<std::string>>& environment = {});
}

#endif
