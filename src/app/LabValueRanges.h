// The ranges of the values that scene files and the command line share, and the checks
// both make, so that a value one of them rejects the other rejects too.
#ifndef LabValueRanges_h
#define LabValueRanges_h

#include "LabLightParameters.h"

#include <string>

namespace lablight
{
struct ValueRange
{
  double low;
  double high;
};

namespace range
{
constexpr double huge = 1e9;
constexpr ValueRange coordinate{ -huge, huge }; // positions, directions, the camera
constexpr ValueRange strength{ 0, 1 };          // ambient and specular strengths
constexpr ValueRange lightColour{ 0, 1000 };    // above 1 is a brighter light
constexpr ValueRange lightRange{ 1e-6, huge };
constexpr ValueRange coefficient{ 0, huge }; // Kc, Kl, Kq
constexpr ValueRange unitColour{ 0, 1 };     // the background
constexpr ValueRange viewAngle{ 1e-3, 179 }; // degrees
constexpr ValueRange scale{ 1e-9, huge };
constexpr ValueRange rotation{ -36000, 36000 }; // degrees
constexpr ValueRange distance{ 0, huge };
constexpr ValueRange cone{ 1e-3, 89.9 };     // a spot light's cones, degrees from its axis
constexpr ValueRange pixels{ 0.1, 1000 };    // a data object's point size and line width
constexpr ValueRange shininess{ 0, 100000 }; // a material's Ns
constexpr ValueRange frameBudget{ 1, 1000 }; // the viewer's interactive frame, ms
}

/// A number as the messages write it (the stream's default: 1e+09, 0.001).
std::string describe(double value);
bool inside(double value, ValueRange range);
/// "2 is out of range [0, 1]".
std::string outOfRange(double value, ValueRange range);

/// Why these are no attenuation, or empty.
std::string attenuationProblem(const Attenuation& attenuation);
/// Why these are no spot light's cones (0 < inner <= outer < 90), or empty.
std::string coneProblem(double inner, double outer);
/// Why this is no direction, or empty.
std::string directionProblem(const Vec3& direction);
/// Why a camera cannot stand at `position` and look at `focalPoint`, or empty.
std::string lookProblem(const Vec3& position, const Vec3& focalPoint);
/// Why `viewUp` cannot be the camera's up, looking from `position` at `focalPoint`, or empty.
std::string viewUpProblem(const Vec3& position, const Vec3& focalPoint, const Vec3& viewUp);
}

#endif
