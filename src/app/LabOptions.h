// The command line of lablight.
#ifndef LabOptions_h
#define LabOptions_h

#include "LabBackend.h"

#include <optional>
#include <string>
#include <vector>

namespace lablight
{
struct Options
{
  std::vector<std::string> files;
  std::string output; // empty: open a window
  int width = 1280;
  int height = 720;
  Backend backend = Backend::Auto;
  bool verbose = false;
  bool quiet = false;
};

/// Parses argv; returns an exit code when the program should stop now (help, version,
/// bad usage, with the message already printed), or nothing to go on.
std::optional<int> parseOptions(int argc, char** argv, Options& options);
}

#endif
