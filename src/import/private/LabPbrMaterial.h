// A glTF actor's physically based material (as vtkGLTFImporter sets it) in the lab's
// terms, since the lab shades the Phong path's colours, not VTK's PBR ones.
#ifndef LabPbrMaterial_h
#define LabPbrMaterial_h

class vtkActor;

namespace lablight
{
/// Makes a PBR property the lab's: Kd the base colour, its map the diffuse map; Ks the
/// metallic workflow's reflectance at normal incidence, mix(0.04, base, metallic), and Ns
/// the Blinn-Phong exponent of the same roughness, 2 / roughness^4 - 2 (1 to 1000); the
/// emissive factor and map the emission; the colours marked linear (glTF's factors are),
/// the maps read as stored, so that the sRGB look decodes their texels as it does map_Kd's.
/// The normal map stays; occlusion and the roughness/metallic map are left out. Actors of
/// other interpolations are left as they are.
void labMaterialFromPbr(vtkActor* actor);
}

#endif
