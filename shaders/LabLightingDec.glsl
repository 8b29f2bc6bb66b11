// The lab's lighting model (shared/lab8-lighting.md), declared before VTK's Light::Dec tag.
// Twin: tests/support/LabLightingReference.cxx computes the same colour on the CPU.
// LabShaderCode.cxx defines LAB_MAX_DIR_LIGHTS and LAB_MAX_SPOT_LIGHTS, the counts in use
// LAB_DIR_LIGHTS and LAB_SPOT_LIGHTS, LAB_UNROLLED_POINT_LIGHTS (up to LAB_MAX_UNROLLED_POINT_LIGHTS
// point lights from uniforms; -1: from the light grid's textures), the index texture's width
// LAB_INDEX_ROW, LAB_PHONG and
// LAB_SRGB and LAB_LINEAR_FACTORS (0 or 1), and LAB_DECLARE_UNIFORMS when the uniforms are not VTK custom uniforms
// (which VTK then declares itself); each map's sampler as LAB_DIFFUSE_MAP, LAB_SPECULAR_MAP,
// LAB_EMISSIVE_MAP and LAB_ALPHA_MAP where there is one, LAB_CUTOUT where they may cut the
// surface out (only then may the shader discard: LabCutouts.h); LAB_SHADOWS, the shadow maps in use,
// with each light's map in labDirShadow, labPointShadow and labSpotShadow (-1: none) and
// LAB_GRID_SHADOWS, the light grid's point lights with one, the
// filter's half side less half a texel LAB_SHADOW_RADIUS (0 to 3, a constant: llvmpipe unrolls
// the taps' loops then, and lab8's shadowed frame costs 1.25 times its plain one, not 1.8),
// and LAB_SHADOW_MAP while a shadow map is drawn.
// Everything here compiles on its own: VTK's shaders that the lab does not light keep it unused.

#if LAB_DECLARE_UNIFORMS
// lablight::LightParameters (src/shading/LabLightParameters.h) in eye space, one array per field.
uniform vec3 labDirDirection[LAB_MAX_DIR_LIGHTS]; // the way the light travels
uniform vec3 labDirColour[LAB_MAX_DIR_LIGHTS];
uniform float labDirAmbient[LAB_MAX_DIR_LIGHTS];
uniform float labDirSpecular[LAB_MAX_DIR_LIGHTS];
uniform vec3 labPointPosition[LAB_MAX_UNROLLED_POINT_LIGHTS]; // a few point lights
uniform vec3 labPointColour[LAB_MAX_UNROLLED_POINT_LIGHTS];
uniform vec3 labPointAttenuation[LAB_MAX_UNROLLED_POINT_LIGHTS]; // Kc, Kl, Kq
uniform float labPointAmbient[LAB_MAX_UNROLLED_POINT_LIGHTS];
uniform float labPointSpecular[LAB_MAX_UNROLLED_POINT_LIGHTS];
// More point lights: vtkLabLightGrid's textures (src/shading/private/LabTileGrid.h says what they hold).
uniform sampler2D labPointLights; // 3 texels a light: position; colour, ambient; Kc Kl Kq, specular
uniform sampler2D labTileLists;   // per cluster (16-pixel tile and depth slice): first index, count
uniform sampler2D labTileIndices; // the lights of each cluster
uniform mat4 labProjection;       // eye to clip, for the fragment's tile
uniform vec2 labTileScale;        // NDC's [0, 1] to tiles
uniform vec3 labTileCount;        // tiles across and up, depth slices
uniform vec2 labSlicing;          // slice = floor(log(depth) * x + y)
uniform vec3 labSpotPosition[LAB_MAX_SPOT_LIGHTS];
uniform vec3 labSpotDirection[LAB_MAX_SPOT_LIGHTS]; // its axis, the way it shines
uniform vec3 labSpotColour[LAB_MAX_SPOT_LIGHTS];
uniform vec3 labSpotAttenuation[LAB_MAX_SPOT_LIGHTS];
uniform float labSpotAmbient[LAB_MAX_SPOT_LIGHTS];
uniform float labSpotSpecular[LAB_MAX_SPOT_LIGHTS];
uniform float labSpotCosInner[LAB_MAX_SPOT_LIGHTS]; // cos of the inner and outer cones
uniform float labSpotCosOuter[LAB_MAX_SPOT_LIGHTS];
uniform float labShininess; // Ns as given: vtkProperty's SpecularPower stops at 128
uniform vec3 labEmission;   // Ke
uniform mat4 labDiffuseTransform; // each map's own -s/-o, after undoing VTK's texture transform
uniform mat4 labSpecularTransform;
uniform mat4 labEmissiveTransform;
uniform mat4 labAlphaTransform;
#if LAB_SHADOWS > 0
// vtkLabShadowMaps (src/shading/private/vtkLabShadowMaps.h): every map a tile of one depth atlas.
uniform sampler2DShadow labShadowAtlas;
uniform mat4 labShadowMatrix[LAB_MAX_SHADOW_TILES]; // eye space to the atlas and the depth it holds
uniform vec4 labShadowTile[LAB_MAX_SHADOW_TILES];   // each tile's texels in the atlas: min, max
uniform vec3 labShadowAxis[LAB_MAX_SHADOW_TILES];   // the way each tile's view looks, eye space
uniform vec4 labShadowMap[LAB_MAX_SHADOWS];         // first tile, texel width, 0, 0
uniform vec3 labShadowPosition[LAB_MAX_SHADOWS];    // the light, eye space
uniform mat3 labEyeToWorld;                         // a point light's faces are the world's axes
uniform vec2 labShadowTexel;                        // one atlas texel
#endif
#endif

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

// What the lights give, before the material: the sums of att·C·a, att·C·max(N·L, 0) and
// att·C·s·k, so that colour = (ambient + diffuse)·base + specular·spec.
struct LabTerms
{
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

// Adds one light, L pointing to it, with `weight` = att·C; `lit` is the share of the light
// that reaches the fragment (a spot's cone times a shadow map's factor), which does not cut
// the ambient term.
void labAddLight(inout LabTerms terms, vec3 L, vec3 weight, float ambientStrength, float specularStrength,
  float lit, vec3 N, vec3 V, float shininess)
{
  terms.ambient += weight * ambientStrength;
  terms.diffuse += weight * (lit * max(dot(N, L), 0.0));
  terms.specular += weight * (lit * specularStrength * labSpecularCoefficient(N, L, V, shininess));
}

// A spot light's soft edge: 1 inside the inner cone, 0 outside the outer, linear in the
// cosine between (LearnOpenGL's soft spot); a hard edge where the cones are equal.
float labSpotCone(vec3 L, vec3 axis, float cosInner, float cosOuter)
{
  float theta = dot(-L, normalize(axis));
  return cosInner > cosOuter ? clamp((theta - cosOuter) / (cosInner - cosOuter), 0.0, 1.0) : step(cosOuter, theta);
}

// sRGB's transfer function, both ways; the identity in the linear colour space.
vec3 labDecode(vec3 c)
{
#if LAB_SRGB
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
#else
  return c;
#endif
}

// A material's colour: decoded as a file's colour is, but where it is linear (glTF's factors).
vec3 labDecodeFactor(vec3 c)
{
#if LAB_LINEAR_FACTORS
  return c;
#else
  return labDecode(c);
#endif
}

vec3 labEncode(vec3 c)
{
#if LAB_SRGB
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
#else
  return c;
#endif
}

vec2 labMapCoordinate(mat4 transform, vec2 tcoord)
{
  vec4 t = transform * vec4(tcoord, 0.0, 1.0);
  return t.xy / t.w;
}

// A normal map's B, the direction of increasing v: VTK takes cross(N, T), which is -B where
// the texture coordinates are mirrored; `sign` is the point's (glTF's tangent w, or the
// winding of u and v where the lab made the tangents), 0 for a mesh without signs: +1.
vec3 labBitangent(vec3 N, vec3 T, float sign)
{
  return sign < 0.0 ? -cross(N, T) : cross(N, T);
}

#if LAB_SHADOWS > 0
// The share of a light that reaches P past the casters in its shadow map s: 1 lit, 0 hidden,
// between at a soft edge: percentage-closer filtering over (2r+1)^2 texels, read by (2r)^2
// taps half a texel off the texels' centres (r = 0: one), each a bilinear mix of four
// comparisons, which together weigh the texels as a tent. Before the lookup P moves off its surface, along N as far as the
// filter reaches sideways times the sine of the surface's tilt from the map's view (so that
// the taps beside P, which see the surface nearer or farther, do not shadow it), and half a
// texel towards the light, both in texels of the map where P falls. The map's kind is a constant
// of the caller (0 parallel, 1 spot, 2 a point light's cube), so each light reads only its own.
float labShadowLit(int s, const int kind, vec3 P, vec3 N, vec3 L)
{
  vec4 map = labShadowMap[s];
  int tile = int(map.x);
  float texel = map.y;
  if (kind > 0)
  {
    vec3 fromLight = P - labShadowPosition[s];
    texel *= length(fromLight);
    if (kind > 1)
    {
      vec3 d = labEyeToWorld * fromLight;
      vec3 a = abs(d);
      tile += a.x >= a.y && a.x >= a.z ? (d.x > 0.0 ? 0 : 1) : (a.y >= a.z ? (d.y > 0.0 ? 2 : 3) : (d.z > 0.0 ? 4 : 5));
    }
  }
  float cosine = abs(dot(N, labShadowAxis[tile]));
  float sine = sqrt(max(1.0 - cosine * cosine, 0.0));
  vec3 biased = P + texel * (N * ((float(LAB_SHADOW_RADIUS) + 1.0) * sine) + L * 0.5);
  vec4 c = labShadowMatrix[tile] * vec4(biased, 1.0);
  vec3 at = c.xyz / c.w;
  vec4 rect = labShadowTile[tile];
  const int taps = max(2 * LAB_SHADOW_RADIUS, 1);
  vec2 first = (0.5 - 0.5 * float(taps)) * labShadowTexel;
  float lit = 0.0;
  for (int y = 0; y < taps; ++y)
  {
    for (int x = 0; x < taps; ++x)
    {
      vec2 tap = at.xy + first + vec2(x, y) * labShadowTexel;
      lit += texture(labShadowAtlas, vec3(clamp(tap, rect.xy, rect.zw), at.z));
    }
  }
  return lit / float(taps * taps);
}
#endif

// One directional, unrolled point or spot light i; `lit` is VTK's shadow-map pass's share.
// LabShaderCode.cxx writes a call for each light with i a constant (LAB_DIR_LIGHT_CALLS,
// LAB_POINT_LIGHT_CALLS, LAB_SPOT_LIGHT_CALLS), so that a light without a shadow map reads
// none: llvmpipe runs a branch in a loop it does not unroll for every light, taken or not.
void labDirLight(const int i, float lit, inout LabTerms terms, vec3 P, vec3 N, vec3 V, float shininess)
{
  vec3 L = normalize(-labDirDirection[i]);
#if LAB_SHADOWS > 0
  if (labDirShadow[i] >= 0)
  {
    lit *= labShadowLit(labDirShadow[i], 0, P, N, L);
  }
#endif
  labAddLight(terms, L, labDecode(labDirColour[i]), labDirAmbient[i], labDirSpecular[i], lit, N, V, shininess);
}

void labPointLight(const int i, inout LabTerms terms, vec3 P, vec3 N, vec3 V, float shininess)
{
  vec3 toLight = labPointPosition[i] - P;
  float d = length(toLight);
  float lit = 1.0;
#if LAB_SHADOWS > 0
  if (labPointShadow[i] >= 0)
  {
    lit = labShadowLit(labPointShadow[i], 2, P, N, toLight / d);
  }
#endif
  labAddLight(terms, toLight / d, labAttenuation(labPointAttenuation[i], d) * labDecode(labPointColour[i]),
    labPointAmbient[i], labPointSpecular[i], lit, N, V, shininess);
}

void labSpotLight(const int i, float lit, inout LabTerms terms, vec3 P, vec3 N, vec3 V, float shininess)
{
  vec3 toLight = labSpotPosition[i] - P;
  float d = length(toLight);
  vec3 L = toLight / d;
  lit *= labSpotCone(L, labSpotDirection[i], labSpotCosInner[i], labSpotCosOuter[i]);
#if LAB_SHADOWS > 0
  if (labSpotShadow[i] >= 0)
  {
    lit *= labShadowLit(labSpotShadow[i], 1, P, N, L);
  }
#endif
  labAddLight(terms, L, labAttenuation(labSpotAttenuation[i], d) * labDecode(labSpotColour[i]), labSpotAmbient[i],
    labSpotSpecular[i], lit, N, V, shininess);
}
