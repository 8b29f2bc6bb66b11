  // The lab's lighting in place of VTK's final lit colour (declarations: LabLightingDec.glsl).
  // VTK's colour code gave diffuseColor (Kd), specularColor (Ks) and opacity (d); its normal
  // code normalVCVSOutput; vertexVC is the eye-space position. LabShaderCode.cxx puts
  // labDirLit[i] and labSpotLit[i], VTK's shadow-map pass's share of each light, before this.
  vec3 labBase = labDecodeFactor(diffuseColor); // Kd x diffuse map texel
  vec3 labSpec = labDecodeFactor(specularColor); // Ks x specular map texel (a map is data: not decoded)
  vec3 labGlow = labDecodeFactor(labEmission);   // Ke x emissive map texel
  float labCutout = 1.0;                   // the alpha of map_d, else of map_Kd
#ifdef LAB_DIFFUSE_MAP
  vec4 labDiffuseTexel = texture(LAB_DIFFUSE_MAP, labMapCoordinate(labDiffuseTransform, tcoordVCVSOutput));
  labBase *= labDecode(labDiffuseTexel.rgb);
  labCutout = labDiffuseTexel.a;
#endif
#ifdef LAB_SPECULAR_MAP
  labSpec *= texture(LAB_SPECULAR_MAP, labMapCoordinate(labSpecularTransform, tcoordVCVSOutput)).rgb;
#endif
#ifdef LAB_EMISSIVE_MAP
  labGlow *= labDecode(texture(LAB_EMISSIVE_MAP, labMapCoordinate(labEmissiveTransform, tcoordVCVSOutput)).rgb);
#endif
#ifdef LAB_ALPHA_MAP
  labCutout = texture(LAB_ALPHA_MAP, labMapCoordinate(labAlphaTransform, tcoordVCVSOutput)).r;
#endif
#ifdef LAB_CUTOUT
  if (labCutout < 0.5)
  {
    discard; // a cut-out: leaves, fences, decals
  }
#endif
#ifdef LAB_SHADOW_MAP
  gl_FragData[0] = vec4(0.0, 0.0, 0.0, 1.0); // a shadow map keeps the depth alone (VTK discards alpha 0)
#else
  // Ns 0 is common in exported files; pow(x, 0) would paint the object white.
  float labN_s = clamp(labShininess, 1.0, 1000.0);
  vec3 labP = vertexVC.xyz;
  vec3 labN = normalVCVSOutput;
  // A parallel camera looks along -z everywhere.
  vec3 labV = cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-labP);
  LabTerms labTerms = LabTerms(vec3(0.0), vec3(0.0), vec3(0.0));
  LAB_DIR_LIGHT_CALLS
#if LAB_UNROLLED_POINT_LIGHTS >= 0
  // A few point lights: uniforms, a call for each, every light everywhere (llvmpipe draws
  // them faster so than from textures).
  LAB_POINT_LIGHT_CALLS
#else
  // The point lights of this fragment's cluster: all but the faintest there, which add up to
  // under the bound (README, "Many lights").
  vec4 labClip = labProjection * vec4(labP, 1.0);
  vec2 labTileXY = clamp(floor((labClip.xy / labClip.w * 0.5 + 0.5) * labTileScale), vec2(0.0), labTileCount.xy - 1.0);
  float labSlice = clamp(floor(log(max(-labP.z, 1e-30)) * labSlicing.x + labSlicing.y), 0.0, labTileCount.z - 1.0);
  vec2 labList = texelFetch(labTileLists, ivec2(labTileXY + vec2(0.0, labTileCount.y * labSlice)), 0).rg;
  for (int j = 0; j < int(labList.y); ++j)
  {
    int e = int(labList.x) + j;
    int i = int(texelFetch(labTileIndices, ivec2(e % LAB_INDEX_ROW, e / LAB_INDEX_ROW), 0).r);
    vec4 position = texelFetch(labPointLights, ivec2(0, i), 0); // w: its shadow map, -1 none
    vec3 toLight = position.xyz - labP;
    float d = length(toLight);
    vec4 colour = texelFetch(labPointLights, ivec2(1, i), 0);
    vec4 k = texelFetch(labPointLights, ivec2(2, i), 0);
    float lit = 1.0;
#if LAB_GRID_SHADOWS > 0 // only then: llvmpipe runs a branch in a loop for each light, taken or not
    if (position.w >= 0.0)
    {
      lit = labShadowLit(int(position.w), 2, labP, labN, toLight / d);
    }
#endif
    labAddLight(labTerms, toLight / d, labAttenuation(k.xyz, d) * labDecode(colour.rgb), colour.a, k.w, lit, labN,
      labV, labN_s);
  }
#endif
  LAB_SPOT_LIGHT_CALLS
  vec3 labColour = (labTerms.ambient + labTerms.diffuse) * labBase + labTerms.specular * labSpec + labGlow;
#ifdef LAB_EDGE_COLOUR
  labColour = mix(labColour, edgeColor, LAB_EDGE_MIX); // VTK's edge code: its edge colour, unlit
#endif
  // VTK's own convention for selections and vertices (ambient 1, diffuse 0): its colour stays.
  bool labOverlay = ambientIntensity == 1.0 && diffuseIntensity == 0.0;
  gl_FragData[0] = labOverlay ? vec4(ambientColor, opacity) : vec4(labEncode(min(labColour, vec3(1.0))), opacity);
#endif
