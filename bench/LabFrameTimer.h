// Frame timing shared by the rendering benchmarks: one frame's wall time, GPU included, and
// the median of many.
#ifndef LabFrameTimer_h
#define LabFrameTimer_h

#include <vtkOpenGLRenderWindow.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

namespace labbench
{
/// LABLIGHT_BENCH_SMOKE=1: tiny sizes and few frames, so that CI keeps the benchmarks alive.
inline bool smoke()
{
  const char* value = std::getenv("LABLIGHT_BENCH_SMOKE");
  return value && *value && *value != '0';
}

inline double frameMs(vtkRenderWindow* window)
{
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  vtkOpenGLRenderWindow::SafeDownCast(window)->WaitForCompletion();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

inline double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}
}

#endif
