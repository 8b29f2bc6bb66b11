// The render backends and the choice between them at run time.
#ifndef LabBackend_h
#define LabBackend_h

#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <string_view>

class vtkRenderWindow;

namespace lablight
{
enum class Backend
{
  Auto,   // x when a window is wanted and a display answers; else egl, then osmesa
  OSMesa, // OSMesa core profile, no display server (libOSMesa preloaded)
  EGL,    // Mesa's surfaceless EGL platform, no display server
  X,      // VTK's own GLX window: interactive on a display, offscreen under Xvfb
};

std::optional<Backend> parseBackend(std::string_view name);
const char* backendName(Backend backend);

/// True when DISPLAY names an X server that accepts a connection.
bool displayReachable();

struct RenderWindowStart
{
  vtkSmartPointer<vtkRenderWindow> window; // null when the backend could not start
  Backend backend = Backend::Auto;         // the backend that was tried last
  std::string error;                       // why it could not start
  bool needsOSMesaPreload = false;         // OSMesa was chosen but is not preloaded
};

/// Starts a render window on the backend; `onScreen` asks for a visible window (x only).
/// Never aborts: a backend that cannot start comes back with its reason.
RenderWindowStart startRenderWindow(Backend backend, bool onScreen);
}

#endif
