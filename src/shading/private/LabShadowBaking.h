// Whether a prop is being drawn into a shadow map (vtkLabShadowMaps or VTK's
// vtkShadowMapBakerPass, from a light's camera), where what depends on the scene's camera need not follow.
#ifndef LabShadowBaking_h
#define LabShadowBaking_h

class vtkProp;

namespace lablight
{
bool bakingShadowMap(vtkProp* prop);
}

#endif
