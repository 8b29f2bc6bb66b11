#include "LabBackend.h"

#include "LabOSMesa.h"
#include "vtkLabEGLRenderWindow.h"
#include "vtkLabOSMesaRenderWindow.h"

#include <vtkRenderWindow.h>

#include <X11/Xlib.h>

#include <cstdlib>

namespace lablight
{
std::optional<Backend> parseBackend(std::string_view name)
{
  for (Backend backend : { Backend::Auto, Backend::OSMesa, Backend::EGL, Backend::X })
  {
    if (name == backendName(backend))
    {
      return backend;
    }
  }
  return std::nullopt;
}

const char* backendName(Backend backend)
{
  switch (backend)
  {
    case Backend::OSMesa:
      return "osmesa";
    case Backend::EGL:
      return "egl";
    case Backend::X:
      return "x";
    case Backend::Auto:
      break;
  }
  return "auto";
}

namespace
{
// One connection, opened once and shared by every X window of the process: closing a
// probe connection can make a lone Xvfb reset just as VTK opens its own.
Display* sharedDisplay()
{
  static Display* const display = []
  {
    const char* name = std::getenv("DISPLAY");
    return name && *name ? XOpenDisplay(name) : nullptr;
  }();
  return display;
}
}

bool displayReachable()
{
  return sharedDisplay() != nullptr;
}

namespace
{
template <class Window>
RenderWindowStart startHeadless(Backend backend)
{
  RenderWindowStart start;
  start.backend = backend;
  auto window = vtkSmartPointer<Window>::New();
  if (window->Start(start.error))
  {
    start.window = window;
  }
  return start;
}

RenderWindowStart startX(bool onScreen)
{
  RenderWindowStart start;
  start.backend = Backend::X;
  if (!displayReachable())
  {
    const char* name = std::getenv("DISPLAY");
    start.error = name && *name ? std::string("cannot open display '") + name + "'" : std::string("DISPLAY is not set");
    return start;
  }
  start.window = vtkSmartPointer<vtkRenderWindow>::New();
  start.window->SetDisplayId(sharedDisplay());
  start.window->SetOffScreenRendering(!onScreen);
  return start;
}

RenderWindowStart startOSMesa()
{
  if (!osmesaPreloaded())
  {
    RenderWindowStart start;
    start.backend = Backend::OSMesa;
    start.needsOSMesaPreload = true;
    start.error = std::string(osmesaLibrary) + " is not preloaded";
    return start;
  }
  return startHeadless<vtkLabOSMesaRenderWindow>(Backend::OSMesa);
}
}

RenderWindowStart startRenderWindow(Backend backend, bool onScreen)
{
  switch (backend)
  {
    case Backend::X:
      return startX(onScreen);
    case Backend::EGL:
      return startHeadless<vtkLabEGLRenderWindow>(Backend::EGL);
    case Backend::OSMesa:
      return startOSMesa();
    case Backend::Auto:
      break;
  }
  if (onScreen && displayReachable())
  {
    return startX(true);
  }
  // A preloaded OSMesa means that auto already fell back to it once.
  if (!osmesaPreloaded())
  {
    RenderWindowStart egl = startHeadless<vtkLabEGLRenderWindow>(Backend::EGL);
    if (egl.window)
    {
      return egl;
    }
  }
  return startOSMesa();
}
}
