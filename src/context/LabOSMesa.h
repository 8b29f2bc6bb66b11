// OSMesa's entry points, found at run time in a preloaded libOSMesa, and the restart
// that preloads it.
#ifndef LabOSMesa_h
#define LabOSMesa_h

#include <string>

namespace lablight
{
/// The soname preloaded for the OSMesa backend.
constexpr const char* osmesaLibrary = "libOSMesa.so.8";

/// True when libOSMesa's gl* come first in this process (it was preloaded).
bool osmesaPreloaded();

/// Starts this program again with libOSMesa preloaded and the same arguments. Returns
/// only on failure, with the reason; a restarted process never restarts again.
std::string restartWithOSMesa(char** argv);
}

#endif
