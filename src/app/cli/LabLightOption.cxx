#include "LabLightOption.h"

#include "LabError.h"
#include "LabExitCode.h"
#include "LabNumbers.h"
#include "LabValueRanges.h"

#include <sstream>
#include <vector>

namespace lablight
{
LightParameters parseLightOption(const std::string& text)
{
  const auto fail = [&text](const std::string& what)
  { throw Error(exitcode::badUsage, "--light '" + text + "': " + what); };
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, ':');)
  {
    parts.push_back(part);
  }
  if (parts.size() < 2)
  {
    fail("expected dir:DX,DY,DZ, point:X,Y,Z or spot:X,Y,Z, then :key=value options");
  }
  LightParameters light;
  if (parts[0] == "point")
  {
    light.type = LightParameters::Type::Point;
  }
  else if (parts[0] == "spot")
  {
    light.type = LightParameters::Type::Spot;
  }
  else if (parts[0] != "dir")
  {
    fail("unknown light type '" + parts[0] + "' (expected dir, point or spot)");
  }
  // Three numbers, each in `bounds`: the scene file's ranges (LabValueRanges.h).
  const auto vec3 = [&](const std::string& value, const std::string& what, ValueRange bounds)
  {
    auto numbers = parseNumbers(value, 3);
    if (!numbers)
    {
      fail(what + ": expected three numbers X,Y,Z, got '" + value + "'");
    }
    for (double c : *numbers)
    {
      if (!inside(c, bounds))
      {
        fail(what + ": " + outOfRange(c, bounds));
      }
    }
    return Vec3{ (*numbers)[0], (*numbers)[1], (*numbers)[2] };
  };
  const auto scalar = [&](const std::string& value, const std::string& what, ValueRange bounds)
  {
    auto number = parseNumbers(value, 1);
    if (!number)
    {
      fail(what + ": expected a number, got '" + value + "'");
    }
    if (!inside((*number)[0], bounds))
    {
      fail(what + ": " + outOfRange((*number)[0], bounds));
    }
    return (*number)[0];
  };
  if (light.isPositional())
  {
    light.position = vec3(parts[1], "position", range::coordinate);
  }
  else
  {
    light.direction = vec3(parts[1], "direction", range::coordinate);
    if (std::string why = directionProblem(light.direction); !why.empty())
    {
      fail("direction: " + why);
    }
  }
  bool attenuationGiven = false;
  bool axisGiven = false;
  for (size_t i = 2; i < parts.size(); ++i)
  {
    const size_t equals = parts[i].find('=');
    const std::string key = parts[i].substr(0, equals);
    const std::string value = equals == std::string::npos ? "" : parts[i].substr(equals + 1);
    if (parts[i] == "shadows")
    {
      light.shadows = true;
      continue;
    }
    if (equals == std::string::npos)
    {
      fail("expected key=value, got '" + parts[i] + "'");
    }
    if (key == "color")
    {
      light.colour = vec3(value, "color", range::lightColour);
    }
    else if (key == "ambient")
    {
      light.ambient = scalar(value, "ambient", range::strength);
    }
    else if (key == "specular")
    {
      light.specular = scalar(value, "specular", range::strength);
    }
    else if (light.isSpot() && key == "dir")
    {
      light.direction = vec3(value, "dir", range::coordinate);
      if (std::string why = directionProblem(light.direction); !why.empty())
      {
        fail("dir: " + why);
      }
      axisGiven = true;
    }
    else if (light.isSpot() && key == "cone")
    {
      auto cones = parseNumbers(value, 2);
      if (!cones)
      {
        fail("cone: expected two numbers INNER,OUTER, got '" + value + "'");
      }
      light.innerCone = (*cones)[0];
      light.outerCone = (*cones)[1];
      if (std::string why = coneProblem(light.innerCone, light.outerCone); !why.empty())
      {
        fail("cone: " + why);
      }
    }
    else if (light.isPositional() && (key == "range" || key == "att"))
    {
      if (attenuationGiven)
      {
        fail("give range or att, once");
      }
      attenuationGiven = true;
      if (key == "range")
      {
        light.range = scalar(value, "range", range::lightRange);
      }
      else
      {
        const Vec3 k = vec3(value, "att", range::coefficient);
        light.attenuation = { k[0], k[1], k[2] };
        if (std::string why = attenuationProblem(light.attenuation); !why.empty())
        {
          fail("att: " + why);
        }
      }
    }
    else
    {
      fail("unknown key '" + key + "' for a " +
        (light.isSpot()       ? "spot"
            : light.isPoint() ? "point"
                              : "directional") +
        " light");
    }
  }
  if (light.isSpot() && !axisGiven)
  {
    fail("a spot light needs dir=DX,DY,DZ");
  }
  return light;
}
}
