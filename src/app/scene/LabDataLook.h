// How a data file is drawn: the array that colours it and its colormap, its representation,
// its material and isosurfaces. The same values come from the command line (--scalars, ...)
// and from a scene's data object ("scalars": ...); the parsers here serve both.
#ifndef LabDataLook_h
#define LabDataLook_h

#include "LabColormaps.h"
#include "LabLightParameters.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace lablight
{
/// --scalars: "NAME", "point:NAME" or "cell:NAME", then ":K" (a component) or ":magnitude".
struct ScalarsChoice
{
  enum class Association
  {
    Any, // point data first, then cell data
    Point,
    Cell,
  };
  Association association = Association::Any;
  std::string name;
  int component = -1; // -1: the magnitude of a vector, or the one value of a scalar
  bool magnitude = false;
};

enum class Representation
{
  Surface,
  Wireframe,
  Points,
  SurfaceWithEdges,
};

/// --material Kd=R,G,B:Ks=R,G,B:Ns=N:Ke=R,G,B; what it leaves out keeps the data's default.
struct MaterialSpec
{
  std::optional<Vec3> kd;
  std::optional<Vec3> ks;
  std::optional<double> ns;
  std::optional<Vec3> emission; // Ke, added after the lights (no emission by default)
};

struct DataLook
{
  std::optional<ScalarsChoice> scalars;
  std::optional<Colormap> colormap;             // none given: viridis
  std::optional<std::array<double, 2>> range;   // none given: the data's range
  std::optional<bool> scalarBar;                // none given: no bar
  std::optional<Vec3> nanColour;                // none given: mid grey
  std::optional<Representation> representation; // none given: surface
  std::optional<double> pointSize;
  std::optional<double> lineWidth;
  std::optional<double> opacity;
  std::optional<MaterialSpec> material;
  std::optional<std::vector<double>> iso; // isosurfaces of isoArray at these values
  std::optional<std::string> isoArray;    // none given: the active point scalars, else the first point array
};

/// What overlays do, part by part: a part given replaces the target's.
template <class T>
void replaceIfGiven(std::optional<T>& target, const std::optional<T>& given)
{
  if (given)
  {
    target = given;
  }
}

/// Replaces what `look` has by what `given` has.
void overlayLook(DataLook& look, const DataLook& given);

/// "NAME", "point:NAME", "cell:NAME", each optionally followed by ":K" or ":magnitude";
/// nothing for an empty name.
std::optional<ScalarsChoice> parseScalars(const std::string& text);
/// "surface", "wireframe", "points" or "surface-with-edges".
std::optional<Representation> parseRepresentation(const std::string& text);
/// How a choice is written back: "cell:velocity:magnitude".
std::string describeScalars(const ScalarsChoice& choice);
}

#endif
