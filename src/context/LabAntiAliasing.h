// Anti-aliasing of a render window: none, VTK's FXAA post-process, or multisampling.
#ifndef LabAntiAliasing_h
#define LabAntiAliasing_h

#include <optional>
#include <string_view>

class vtkRenderWindow;

namespace lablight
{
enum class AntiAliasing
{
  None, // "none": one sample a pixel
  FXAA, // "fxaa": VTK's fast approximate anti-aliasing on each renderer's image
  MSAA, // "msaa": 8 samples a pixel (multisampled framebuffers)
};

std::optional<AntiAliasing> parseAntiAliasing(std::string_view name);
const char* antiAliasingName(AntiAliasing mode);

/// Sets the window's samples and its renderers' FXAA; before the first render for MSAA.
void setAntiAliasing(vtkRenderWindow* window, AntiAliasing mode);
}

#endif
