// The render windows a batch worker keeps from case to case: one per backend and
// multisampling (which is fixed once a window has its framebuffers), each case given the
// window with no renderer left in it.
#ifndef LabWindowCache_h
#define LabWindowCache_h

#include "LabAntiAliasing.h"
#include "LabBackend.h"

#include <map>
#include <utility>

namespace lablight
{
class WindowCache
{
public:
  /// A started offscreen window for the case, the same one as the last case's with these
  /// settings; a backend that cannot start is not kept, so each case gets its reason.
  RenderWindowStart acquire(Backend backend, AntiAliasing antiAliasing);
  /// Takes the case's renderers out of every window, with their graphics resources.
  void clear();
  ~WindowCache();

private:
  std::map<std::pair<Backend, bool>, RenderWindowStart> Windows;
};
}

#endif
