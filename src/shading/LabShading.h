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

/// Shadows are the lab shading's own: a vtkLabLight with Shadows on (makeLight's `shadows`)
/// casts them, of any kind, up to maxShadowedLights a frame; the lab draws their maps (one
/// depth atlas a renderer) when a light, an opaque caster or these settings change, not when
/// the camera moves. Where an opaque surface is between a fragment and the light, the light
/// gives only its ambient term.
struct ShadowSettings
{
  int resolution = 2048; // a directional or spot map's side in texels; a point light's six faces half that
  int kernel = 3;        // the side of the percentage-closer filter in texels: 1, 3, 5 or 7
};
void setShadowSettings(vtkRenderer* renderer, const ShadowSettings& settings);
ShadowSettings shadowSettings(vtkRenderer* renderer);

/// Turns shadows on or off for every vtkLabLight of the renderer.
void setShadows(vtkRenderer* renderer, bool on);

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
