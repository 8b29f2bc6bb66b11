// The lab's light, defined once: its parameters and their defaults (the contract in
// shared/lab8-lighting.md). Scene files, --light, the light constructors (LabLights.h),
// vtkLabLight and the light rig all read these; the GLSL structs (shaders/) mirror them.
#ifndef LabLightParameters_h
#define LabLightParameters_h

#include <array>
#include <optional>

namespace lablight
{
/// The one 3-vector of the library and the app: positions, directions, colours.
using Vec3 = std::array<double, 3>;

/// Point-light attenuation 1 / (Kc + Kl*d + Kq*d^2); the default does not fade.
struct Attenuation
{
  double constant = 1.0;  // Kc
  double linear = 0.0;    // Kl
  double quadratic = 0.0; // Kq
};

inline bool operator==(const Attenuation& a, const Attenuation& b)
{
  return a.constant == b.constant && a.linear == b.linear && a.quadratic == b.quadratic;
}

inline bool operator!=(const Attenuation& a, const Attenuation& b)
{
  return !(a == b);
}

/// The lab's ambientStrength and specularStrength, for any light that gives none.
constexpr double defaultAmbientStrength = 0.2;
constexpr double defaultSpecularStrength = 0.5;
/// A spot light's cones (LearnOpenGL's "Light casters"), in degrees from its axis.
constexpr double defaultInnerCone = 12.5;
constexpr double defaultOuterCone = 17.5;
/// The lab's own example coefficients, for a point light given no range or attenuation.
constexpr Attenuation labExampleAttenuation{ 1.0, 0.0045, 0.0075 };

struct LightParameters
{
  enum class Type
  {
    Directional,
    Point,
    Spot
  };
  Type type = Type::Directional;
  Vec3 direction{ 0, -1, 0 }; // directional: the way the light travels; spot: its axis
  Vec3 position{ 0, 0, 0 };   // point and spot
  Vec3 colour{ 1, 1, 1 };     // C; above 1 is a brighter light
  double ambient = defaultAmbientStrength;
  double specular = defaultSpecularStrength;
  std::optional<double> range;                     // a point light's Ogre3D row, picked by range
  Attenuation attenuation = labExampleAttenuation; // used when no range is given
  bool followCamera = false;                       // given in camera coordinates, moving with the camera
  double innerCone = defaultInnerCone;             // spot: degrees from the axis, full light inside
  double outerCone = defaultOuterCone;             // spot: no diffuse or specular light outside
  bool shadows = false;                            // casts shadows (vtkLabLight::Shadows)
  int shadowMap = -1; // the light rig's: its shadow map among the renderer's, -1 none

  bool isPoint() const { return this->type == Type::Point; }
  bool isSpot() const { return this->type == Type::Spot; }
  /// Point and spot lights: a position, and attenuation over the distance.
  bool isPositional() const { return this->isPoint() || this->isSpot(); }
};

/// A directional light travelling along `direction`.
inline LightParameters directionalLight(const Vec3& direction, const Vec3& colour = { 1, 1, 1 },
  double ambient = defaultAmbientStrength, double specular = defaultSpecularStrength)
{
  LightParameters light;
  light.direction = direction;
  light.colour = colour;
  light.ambient = ambient;
  light.specular = specular;
  return light;
}

/// A point light at `position`, fading by `attenuation`.
inline LightParameters pointLight(const Vec3& position, const Attenuation& attenuation,
  const Vec3& colour = { 1, 1, 1 }, double ambient = defaultAmbientStrength, double specular = defaultSpecularStrength)
{
  LightParameters light;
  light.type = LightParameters::Type::Point;
  light.position = position;
  light.attenuation = attenuation;
  light.colour = colour;
  light.ambient = ambient;
  light.specular = specular;
  return light;
}

/// A spot light at `position` shining along `direction`, full inside `innerCone`, fading to
/// nothing at `outerCone` (degrees), and with distance by `attenuation`.
inline LightParameters spotLight(const Vec3& position, const Vec3& direction, double innerCone, double outerCone,
  const Attenuation& attenuation, const Vec3& colour = { 1, 1, 1 }, double ambient = defaultAmbientStrength,
  double specular = defaultSpecularStrength)
{
  LightParameters light = pointLight(position, attenuation, colour, ambient, specular);
  light.type = LightParameters::Type::Spot;
  light.direction = direction;
  light.innerCone = innerCone;
  light.outerCone = outerCone;
  return light;
}
}

#endif
