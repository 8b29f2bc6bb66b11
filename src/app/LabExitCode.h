// The exit codes of lablight, as documented in the README.
#ifndef LabExitCode_h
#define LabExitCode_h

namespace lablight::exitcode
{
constexpr int done = 0;
constexpr int badInput = 1;
constexpr int badUsage = 2;
constexpr int backendFailure = 3;
constexpr int referenceMismatch = 4;
}

#endif
