// The lab's lighting model (shared/lab8-lighting.md), declared in place of VTK's Light::Dec tag.
// Twin: tests/LabLightingReference.cxx computes the same colour on the CPU for the tests.
// The mapper defines LAB_MAX_DIR_LIGHTS, LAB_MAX_POINT_LIGHTS, the counts in use
// LAB_DIR_LIGHTS and LAB_POINT_LIGHTS, and LAB_PHONG (0 or 1) before this.

// DirLight and PointLight are lablight::LightParameters (src/shading/LabLightParameters.h) in
// eye space, as the light rig sends them.
struct DirLight
{
  vec3 direction; // eye space, the way the light travels
  vec3 colour;
  float ambientStrength;
  float specularStrength;
};

struct PointLight
{
  vec3 position; // eye space
  vec3 colour;
  vec3 attenuation; // Kc, Kl, Kq
  float ambientStrength;
  float specularStrength;
};

struct Material
{
  vec3 base; // Kd x diffuse map texel
  vec3 spec; // Ks x specular map texel
  float shininess;
};

uniform DirLight dirLights[LAB_MAX_DIR_LIGHTS];
uniform PointLight pointLights[LAB_MAX_POINT_LIGHTS];

float attenuation(PointLight light, float d)
{
  return 1.0 / (light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d);
}

// The specular cosine raised to the shininess: Blinn-Phong's half vector, or Phong's
// reflection vector, which the lab shows cut off once V and R are 90 degrees apart.
float specularCoefficient(vec3 N, vec3 L, vec3 V, float shininess)
{
#if LAB_PHONG
  return pow(max(dot(reflect(-L, N), V), 0.0), shininess);
#else
  return pow(max(dot(N, normalize(L + V)), 0.0), shininess);
#endif
}

// One light's ambient, diffuse and specular terms before attenuation; L points to the light.
vec3 shade(vec3 L, vec3 colour, float ambientStrength, float specularStrength, vec3 N, vec3 V,
  Material material)
{
  float diffuse = max(dot(N, L), 0.0);
  float specular = specularStrength * specularCoefficient(N, L, V, material.shininess);
  return colour * ((ambientStrength + diffuse) * material.base + specular * material.spec);
}

vec3 dirLightColour(DirLight light, vec3 N, vec3 V, Material material)
{
  vec3 L = normalize(-light.direction);
  return shade(L, light.colour, light.ambientStrength, light.specularStrength, N, V, material);
}

vec3 pointLightColour(PointLight light, vec3 P, vec3 N, vec3 V, Material material)
{
  vec3 toLight = light.position - P;
  float d = length(toLight);
  return attenuation(light, d) *
    shade(toLight / d, light.colour, light.ambientStrength, light.specularStrength, N, V, material);
}
