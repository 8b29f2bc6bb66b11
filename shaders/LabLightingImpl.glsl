  // The lab's lighting in place of VTK's Light::Impl tag (functions: LabLightingDec.glsl).
  // Tag names must not appear in these comments: VTK would substitute them.
  // VTK's colour code gave diffuseColor (Kd), specularColor (Ks), specularPower (Ns) and
  // opacity (d); its normal code gave normalVCVSOutput; vertexVC is the eye-space position.
  Material material;
  material.base = diffuseColor;
  material.spec = specularColor;
#ifdef LAB_DIFFUSE_MAP
  material.base *= texture(LAB_DIFFUSE_MAP, tcoordVCVSOutput).rgb;
#endif
#ifdef LAB_SPECULAR_MAP
  material.spec *= texture(LAB_SPECULAR_MAP, tcoordVCVSOutput).rgb;
#endif
  // Ns 0 is common in exported files; pow(x, 0) would paint the object white.
  material.shininess = clamp(specularPower, 1.0, 1000.0);

  vec3 labP = vertexVC.xyz;
  vec3 labN = normalVCVSOutput;
  vec3 labV = normalize(-labP);
  vec3 labColour = vec3(0.0);
  for (int i = 0; i < LAB_DIR_LIGHTS; ++i)
  {
    labColour += dirLightColour(dirLights[i], labN, labV, material);
  }
  for (int i = 0; i < LAB_POINT_LIGHTS; ++i)
  {
    labColour += pointLightColour(pointLights[i], labP, labN, labV, material);
  }
  gl_FragData[0] = vec4(min(labColour, vec3(1.0)), opacity);
