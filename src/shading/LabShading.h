// Applying the lab's lighting to a whole scene, or one actor, in one call.
#ifndef LabShading_h
#define LabShading_h

#include "LabColorSpace.h"
#include "LabShadingModel.h"

#include <functional>

class vtkActor;
class vtkRenderer;

namespace lablight
{
/// Gives every actor of the renderer the lab's lighting with `model`: each plain polydata
/// mapper is replaced by a vtkLabPolyDataMapper with its input and settings, lab mappers
/// switch model, and composite, glyph and other OpenGL polydata mappers get the shading
/// attached (attachLabShading). Returns how many actors kept another kind of mapper
/// (volumes, images, 2D), unshaded by the lab.
int applyLabShading(vtkRenderer* renderer, ShadingModel model = ShadingModel::BlinnPhong);

/// The same for one actor. Returns false when its mapper is of another kind and was kept.
bool applyLabShading(vtkActor* actor, ShadingModel model = ShadingModel::BlinnPhong);

/// Gives one actor of the renderer the lab's lighting and leaves its mapper as it is: the
/// same GLSL goes in through the actor's vtkShaderProperty, and the renderer's lights as its
/// custom uniforms before each render. For mappers that draw through vtkOpenGLPolyDataMapper's
/// shaders (polydata, composite data, vtkGlyph3DMapper; false for others); the actor's own
/// fragment shader replacements give way to the lab's. Attaching again switches the model.
bool attachLabShading(vtkActor* actor, vtkRenderer* renderer, ShadingModel model = ShadingModel::BlinnPhong);

/// Draws shadows for the renderer's directional and spot lights whose ShadowAttenuation is
/// above 0 (makeLight gives 1 to lights with `shadows`): VTK's shadow-map pass, with maps of
/// `resolution` texels a side, in place of the renderer's opaque pass; its other steps
/// (translucency, overlays) stay. The lab's code takes the maps' factors (a hidden fragment
/// keeps the light's ambient term). Off: the renderer's default passes again.
void setShadows(vtkRenderer* renderer, bool on, int resolution = 2048);

/// Calls `visit` with each actor of the renderer, in the renderer's order.
void forEachActor(vtkRenderer* renderer, const std::function<void(vtkActor*)>& visit);

/// What the lab shading of an actor is compiled for, besides its lights and its material.
struct LabLook
{
  ShadingModel model = ShadingModel::BlinnPhong;
  bool maps = true; // false: every map's texel is 1
  ColorSpace colorSpace = ColorSpace::Linear;
};

/// Sets the look of the actor's lab shading, whichever way it has it (a vtkLabPolyDataMapper
/// or attached); false when it has none.
bool setLabLook(vtkActor* actor, const LabLook& look);

/// Sets the look of every actor of the renderer that has the lab shading.
void setLabLook(vtkRenderer* renderer, const LabLook& look);
}

#endif
