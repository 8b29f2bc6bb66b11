#include "LabWindowCache.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

namespace lablight
{
RenderWindowStart WindowCache::acquire(Backend backend, AntiAliasing antiAliasing)
{
  const std::pair key{ backend, antiAliasing == AntiAliasing::MSAA };
  if (auto kept = this->Windows.find(key); kept != this->Windows.end())
  {
    return kept->second;
  }
  RenderWindowStart start = startRenderWindow(backend, false);
  if (start.window)
  {
    this->Windows[key] = start;
  }
  return start;
}

void WindowCache::clear()
{
  for (auto& [key, start] : this->Windows)
  {
    vtkRenderWindow* window = start.window;
    while (vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer())
    {
      renderer->ReleaseGraphicsResources(window);
      window->RemoveRenderer(renderer);
    }
  }
}

WindowCache::~WindowCache()
{
  this->clear();
}
}
