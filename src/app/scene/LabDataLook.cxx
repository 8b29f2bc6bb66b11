#include "LabDataLook.h"

#include <algorithm>
#include <cctype>

namespace lablight
{
void overlayLook(DataLook& look, const DataLook& given)
{
  replaceIfGiven(look.scalars, given.scalars);
  replaceIfGiven(look.colormap, given.colormap);
  replaceIfGiven(look.range, given.range);
  replaceIfGiven(look.scalarBar, given.scalarBar);
  replaceIfGiven(look.nanColour, given.nanColour);
  replaceIfGiven(look.representation, given.representation);
  replaceIfGiven(look.pointSize, given.pointSize);
  replaceIfGiven(look.lineWidth, given.lineWidth);
  replaceIfGiven(look.opacity, given.opacity);
  replaceIfGiven(look.material, given.material);
  replaceIfGiven(look.iso, given.iso);
  replaceIfGiven(look.isoArray, given.isoArray);
}

std::optional<ScalarsChoice> parseScalars(const std::string& text)
{
  ScalarsChoice choice;
  std::string rest = text;
  if (rest.rfind("point:", 0) == 0)
  {
    choice.association = ScalarsChoice::Association::Point;
    rest = rest.substr(6);
  }
  else if (rest.rfind("cell:", 0) == 0)
  {
    choice.association = ScalarsChoice::Association::Cell;
    rest = rest.substr(5);
  }
  // A last ":magnitude" or ":K" picks a component; other colons belong to the name.
  if (const size_t colon = rest.rfind(':'); colon != std::string::npos)
  {
    const std::string tail = rest.substr(colon + 1);
    const bool digits = !tail.empty() && tail.size() <= 4 &&
      std::all_of(tail.begin(), tail.end(), [](unsigned char c) { return std::isdigit(c); });
    if (tail == "magnitude")
    {
      choice.magnitude = true;
      rest.resize(colon);
    }
    else if (digits)
    {
      choice.component = std::stoi(tail);
      rest.resize(colon);
    }
  }
  if (rest.empty())
  {
    return std::nullopt;
  }
  choice.name = rest;
  return choice;
}

std::optional<Representation> parseRepresentation(const std::string& text)
{
  if (text == "surface")
  {
    return Representation::Surface;
  }
  if (text == "wireframe")
  {
    return Representation::Wireframe;
  }
  if (text == "points")
  {
    return Representation::Points;
  }
  if (text == "surface-with-edges")
  {
    return Representation::SurfaceWithEdges;
  }
  return std::nullopt;
}

std::string describeScalars(const ScalarsChoice& choice)
{
  std::string text = choice.association == ScalarsChoice::Association::Point ? "point:"
    : choice.association == ScalarsChoice::Association::Cell                 ? "cell:"
                                                                             : "";
  text += choice.name;
  if (choice.magnitude)
  {
    text += ":magnitude";
  }
  else if (choice.component >= 0)
  {
    text += ":" + std::to_string(choice.component);
  }
  return text;
}
}
