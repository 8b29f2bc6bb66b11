// vtkLabShadowMaps: a renderer's shadow maps, the depth of what casts shadows as each
// shadowed light sees it (LabShadowFrusta.h), in one depth atlas shared by every actor the
// lab shades there. The maps are drawn by the renderer's own props, with the light's camera,
// while this pass is listed among their render passes (the lab's code then keeps its depth
// and cut-outs and skips the lighting), and again only when a light, a caster or the
// settings change: a moving camera reuses them.
#ifndef vtkLabShadowMaps_h
#define vtkLabShadowMaps_h

#include "LabLightRig.h"
#include "LabShading.h" // ShadowSettings
#include "LabShadowFrusta.h"

#include <vtkNew.h>
#include <vtkOpenGLRenderPass.h>

#include <array>
#include <vector>

class vtkCamera;
class vtkOpenGLFramebufferObject;
class vtkRenderer;
class vtkTextureObject;

namespace lablight
{
constexpr int maxShadowTiles = 6 * maxShadowedLights; // a point light's six faces each

/// What the lab's shader reads the maps with (setLabUniforms sets them), for one camera.
struct ShadowUniforms
{
  int atlas = 0;                                             // texture unit
  std::vector<float> matrices;                               // eye to atlas, per tile, column-major
  std::vector<float> tiles;                                  // per tile: its rectangle in the atlas, inset
  std::vector<float> axes;                                   // per tile: the way its view looks, eye space
  std::vector<float> maps;                                   // per map: first tile, texel, 0, 0
  std::vector<float> positions;                              // per map: the light's eye-space position
  std::array<float, 9> eyeToWorld{ 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // rotation, column-major
  std::array<float, 2> texel{};                              // an atlas texel, in atlas coordinates
};
}

class vtkLabShadowMaps : public vtkOpenGLRenderPass
{
public:
  static vtkLabShadowMaps* New();
  vtkTypeMacro(vtkLabShadowMaps, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The renderer's maps, made on first use and kept in its information.
  static vtkLabShadowMaps* Of(vtkRenderer* renderer);

  void SetSettings(const lablight::ShadowSettings& settings);
  const lablight::ShadowSettings& GetSettings() const { return this->Settings; }

  /// Draws the maps of the renderer's shadowed lights where a light, a caster or the settings
  /// changed since they were drawn; at most once a frame, and not while they are being drawn.
  /// Returns whether it drew them.
  bool Update(vtkRenderer* renderer);

  /// The uniforms for the renderer's active camera, padded to the shader's array sizes, made
  /// once a frame for all its actors; the atlas bound until the render ends.
  const lablight::ShadowUniforms& Prepare(vtkRenderer* renderer);

  /// Whether the maps are being drawn now (the props draw depth alone).
  bool Drawing() const { return this->InDraw; }

  /// How many times the maps were drawn: a frame that changes nothing draws none.
  vtkGetMacro(Draws, int);

  /// The maps as laid out when last drawn (tests check their frusta).
  const lablight::ShadowLayout& GetLayout() const { return this->Layout; }

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader, std::string& fragmentShader,
    vtkAbstractMapper* mapper, vtkProp* prop) override;
  void Render(const vtkRenderState*) override {}
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkLabShadowMaps();
  ~vtkLabShadowMaps() override;

private:
  vtkLabShadowMaps(const vtkLabShadowMaps&) = delete;
  void operator=(const vtkLabShadowMaps&) = delete;

  void Draw(vtkRenderer* renderer, const std::vector<vtkProp*>& casters);
  lablight::ShadowUniforms UniformsFor(vtkRenderer* renderer);
  void EndFrame();

  lablight::ShadowSettings Settings;
  lablight::ShadowLayout Layout;
  vtkNew<vtkTextureObject> Atlas;
  vtkOpenGLFramebufferObject* Framebuffer = nullptr;
  std::vector<double> DrawnFor; // the lights, casters and settings the maps hold
  bool InDraw = false;
  bool UpdatedThisFrame = false;
  bool PreparedThisFrame = false;
  lablight::ShadowUniforms FrameUniforms;
  int Draws = 0;
};

#endif
