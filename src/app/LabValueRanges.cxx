#include "LabValueRanges.h"

#include <cmath>
#include <sstream>

namespace lablight
{
std::string describe(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

bool inside(double value, ValueRange range)
{
  return std::isfinite(value) && value >= range.low && value <= range.high;
}

std::string outOfRange(double value, ValueRange range)
{
  return describe(value) + " is out of range [" + describe(range.low) + ", " + describe(range.high) + "]";
}

std::string attenuationProblem(const Attenuation& attenuation)
{
  return attenuation.constant > 0 ? std::string() : "Kc must be above 0 (the light would divide by zero)";
}

std::string coneProblem(double inner, double outer)
{
  for (double angle : { inner, outer })
  {
    if (!inside(angle, range::cone))
    {
      return outOfRange(angle, range::cone);
    }
  }
  return inner <= outer ? "" : "the inner cone " + describe(inner) + " is wider than the outer " + describe(outer);
}

std::string directionProblem(const Vec3& direction)
{
  const bool zero = direction[0] == 0 && direction[1] == 0 && direction[2] == 0;
  return zero ? "a direction cannot be zero" : std::string();
}

std::string lookProblem(const Vec3& position, const Vec3& focalPoint)
{
  return position == focalPoint ? "the camera cannot look at its own position" : std::string();
}

std::string viewUpProblem(const Vec3& position, const Vec3& focalPoint, const Vec3& viewUp)
{
  const Vec3& p = position;
  const Vec3& f = focalPoint;
  const Vec3& u = viewUp;
  const Vec3 d{ f[0] - p[0], f[1] - p[1], f[2] - p[2] };
  const Vec3 side{ d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0] };
  const double length = std::sqrt(side[0] * side[0] + side[1] * side[1] + side[2] * side[2]);
  const double scale =
    std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  return length <= 1e-9 * scale ? "it lies along the line of sight" : std::string();
}
}
