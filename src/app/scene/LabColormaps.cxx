#include "LabColormaps.h"

#include <vtkColorTransferFunction.h>

#include <array>
#include <vector>

namespace lablight
{
namespace
{
struct ControlPoint
{
  double at; // 0 to 1 along the range
  std::array<double, 3> rgb;
};

// matplotlib's _cm_listed.py (van der Walt and Smith), entries 0, 32, 64, ... 224 and 255.
const std::vector<ControlPoint> viridis{ { 0.0, { 0.267004, 0.004874, 0.329415 } },
  { 0.125, { 0.282623, 0.140926, 0.457517 } }, { 0.25, { 0.229739, 0.322361, 0.545706 } },
  { 0.375, { 0.172719, 0.448791, 0.557885 } }, { 0.5, { 0.127568, 0.566949, 0.550556 } },
  { 0.625, { 0.157851, 0.683765, 0.501686 } }, { 0.75, { 0.369214, 0.788888, 0.382914 } },
  { 0.875, { 0.678489, 0.863742, 0.189503 } }, { 1.0, { 0.993248, 0.906157, 0.143936 } } };
const std::vector<ControlPoint> inferno{ { 0.0, { 0.001462, 0.000466, 0.013866 } },
  { 0.125, { 0.102815, 0.063010, 0.254627 } }, { 0.25, { 0.341500, 0.062325, 0.429425 } },
  { 0.375, { 0.550287, 0.161158, 0.405353 } }, { 0.5, { 0.735683, 0.215906, 0.330245 } },
  { 0.625, { 0.904281, 0.337445, 0.197636 } }, { 0.75, { 0.978422, 0.557937, 0.034931 } },
  { 0.875, { 0.954506, 0.797674, 0.268082 } }, { 1.0, { 0.988362, 0.998364, 0.644924 } } };
// Moreland, "Diverging Color Maps for Scientific Visualization" (2009): its end points,
// interpolated through the white middle in his Msh space (VTK's diverging colour space).
const std::vector<ControlPoint> coolWarm{ { 0.0, { 0.229806, 0.298718, 0.753683 } },
  { 1.0, { 0.705673, 0.0155562, 0.150233 } } };
const std::vector<ControlPoint> grayscale{ { 0.0, { 0, 0, 0 } }, { 1.0, { 1, 1, 1 } } };
// The HSV rainbow of VTK's default lookup table: hue 240 degrees (blue) to 0 (red).
const std::vector<ControlPoint> rainbow{ { 0.0, { 0, 0, 1 } }, { 0.25, { 0, 1, 1 } }, { 0.5, { 0, 1, 0 } },
  { 0.75, { 1, 1, 0 } }, { 1.0, { 1, 0, 0 } } };

struct Entry
{
  Colormap colormap;
  const char* name;
  const std::vector<ControlPoint>* points;
};

const std::array<Entry, 5> entries{ { { Colormap::Viridis, "viridis", &viridis },
  { Colormap::Inferno, "inferno", &inferno }, { Colormap::CoolWarm, "cool-warm", &coolWarm },
  { Colormap::Grayscale, "grayscale", &grayscale }, { Colormap::Rainbow, "rainbow", &rainbow } } };

const Entry& entryOf(Colormap colormap)
{
  for (const Entry& entry : entries)
  {
    if (entry.colormap == colormap)
    {
      return entry;
    }
  }
  return entries[0];
}
}

std::optional<Colormap> parseColormap(const std::string& name)
{
  for (const Entry& entry : entries)
  {
    if (name == entry.name)
    {
      return entry.colormap;
    }
  }
  return std::nullopt;
}

const char* colormapName(Colormap colormap)
{
  return entryOf(colormap).name;
}

const char* colormapNames()
{
  return "viridis, inferno, cool-warm, grayscale or rainbow";
}

vtkSmartPointer<vtkColorTransferFunction> makeColormap(Colormap colormap, double low, double high)
{
  auto function = vtkSmartPointer<vtkColorTransferFunction>::New();
  if (colormap == Colormap::CoolWarm)
  {
    function->SetColorSpaceToDiverging();
  }
  const double width = high > low ? high - low : 1.0; // one value: the whole map over a unit range
  for (const ControlPoint& point : *entryOf(colormap).points)
  {
    function->AddRGBPoint(low + point.at * width, point.rgb[0], point.rgb[1], point.rgb[2]);
  }
  function->ClampingOn();
  return function;
}
}
