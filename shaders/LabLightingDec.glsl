// The lab's lighting model (shared/lab8-lighting.md), declared before VTK's Light::Dec tag.
// Twin: tests/support/LabLightingReference.cxx computes the same colour on the CPU.
// LabShaderCode.cxx defines LAB_MAX_DIR_LIGHTS, LAB_MAX_POINT_LIGHTS, the counts in use
// LAB_DIR_LIGHTS and LAB_POINT_LIGHTS, LAB_PHONG (0 or 1), and LAB_DECLARE_UNIFORMS when
// the uniforms are not VTK custom uniforms (which VTK then declares itself).
// Everything here compiles on its own: VTK's shaders that the lab does not light keep it unused.

#if LAB_DECLARE_UNIFORMS
// lablight::LightParameters (src/shading/LabLightParameters.h) in eye space, one array per field.
uniform vec3 labDirDirection[LAB_MAX_DIR_LIGHTS]; // the way the light travels
uniform vec3 labDirColour[LAB_MAX_DIR_LIGHTS];
uniform float labDirAmbient[LAB_MAX_DIR_LIGHTS];
uniform float labDirSpecular[LAB_MAX_DIR_LIGHTS];
uniform vec3 labPointPosition[LAB_MAX_POINT_LIGHTS];
uniform vec3 labPointColour[LAB_MAX_POINT_LIGHTS];
uniform vec3 labPointAttenuation[LAB_MAX_POINT_LIGHTS]; // Kc, Kl, Kq
uniform float labPointAmbient[LAB_MAX_POINT_LIGHTS];
uniform float labPointSpecular[LAB_MAX_POINT_LIGHTS];
uniform float labShininess; // Ns as given: vtkProperty's SpecularPower stops at 128
uniform mat4 labDiffuseTransform; // each map's own -s/-o, after undoing VTK's texture transform
uniform mat4 labSpecularTransform;
#endif

struct LabMaterial
{
  vec3 base; // Kd x diffuse map texel
  vec3 spec; // Ks x specular map texel
  float shininess;
};

float labAttenuation(vec3 k, float d)
{
  return 1.0 / (k.x + k.y * d + k.z * d * d);
}

// The specular cosine raised to the shininess: Blinn-Phong's half vector, or Phong's
// reflection vector, which the lab shows cut off once V and R are 90 degrees apart.
float labSpecularCoefficient(vec3 N, vec3 L, vec3 V, float shininess)
{
#if LAB_PHONG
  return pow(max(dot(reflect(-L, N), V), 0.0), shininess);
#else
  return pow(max(dot(N, normalize(L + V)), 0.0), shininess);
#endif
}

// One light's ambient, diffuse and specular terms before attenuation; L points to the light.
// `lit` is the share of the light that reaches the fragment (a shadow map's factor): the
// ambient term is not cut by it.
vec3 labShade(vec3 L, vec3 colour, float ambientStrength, float specularStrength, float lit, vec3 N, vec3 V,
  LabMaterial material)
{
  float diffuse = max(dot(N, L), 0.0);
  float specular = specularStrength * labSpecularCoefficient(N, L, V, material.shininess);
  return colour * ((ambientStrength + lit * diffuse) * material.base + lit * specular * material.spec);
}

vec2 labMapCoordinate(mat4 transform, vec2 tcoord)
{
  vec4 t = transform * vec4(tcoord, 0.0, 1.0);
  return t.xy / t.w;
}
