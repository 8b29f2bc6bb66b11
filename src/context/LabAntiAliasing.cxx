#include "LabAntiAliasing.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

namespace lablight
{
std::optional<AntiAliasing> parseAntiAliasing(std::string_view name)
{
  if (name == "none")
  {
    return AntiAliasing::None;
  }
  if (name == "fxaa")
  {
    return AntiAliasing::FXAA;
  }
  if (name == "msaa")
  {
    return AntiAliasing::MSAA;
  }
  return std::nullopt;
}

const char* antiAliasingName(AntiAliasing mode)
{
  return mode == AntiAliasing::FXAA ? "fxaa" : mode == AntiAliasing::MSAA ? "msaa" : "none";
}

void setAntiAliasing(vtkRenderWindow* window, AntiAliasing mode)
{
  window->SetMultiSamples(mode == AntiAliasing::MSAA ? 8 : 0);
  vtkRendererCollection* renderers = window->GetRenderers();
  vtkCollectionSimpleIterator it;
  renderers->InitTraversal(it);
  while (vtkRenderer* renderer = renderers->GetNextRenderer(it))
  {
    renderer->SetUseFXAA(mode == AntiAliasing::FXAA);
  }
}
}
