// The one way an error travels in lablight: thrown by cli/, scene/ and output/ code with its
// exit code (LabExitCode.h) and its one-line message, caught once in main.
#ifndef LabError_h
#define LabError_h

#include <stdexcept>
#include <string>

namespace lablight
{
struct Error : std::runtime_error
{
  Error(int exitCode, const std::string& line)
    : std::runtime_error(line)
    , code(exitCode)
  {
  }

  int code; // the exit code, as in LabExitCode.h
};
}

#endif
