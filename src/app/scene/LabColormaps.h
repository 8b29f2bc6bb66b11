// The colormaps of --colormap, each from its published control points (sources in the README).
#ifndef LabColormaps_h
#define LabColormaps_h

#include <vtkSmartPointer.h>

#include <optional>
#include <string>

class vtkColorTransferFunction;

namespace lablight
{
enum class Colormap
{
  Viridis,
  Inferno,
  CoolWarm,
  Grayscale,
  Rainbow,
};

/// "viridis", "inferno", "cool-warm", "grayscale" or "rainbow"; nothing for another name.
std::optional<Colormap> parseColormap(const std::string& name);
const char* colormapName(Colormap colormap);
/// The names parseColormap accepts, for messages: "viridis, inferno, cool-warm, grayscale or rainbow".
const char* colormapNames();

/// The colormap over [low, high], its control points placed along that range.
vtkSmartPointer<vtkColorTransferFunction> makeColormap(Colormap colormap, double low, double high);
}

#endif
