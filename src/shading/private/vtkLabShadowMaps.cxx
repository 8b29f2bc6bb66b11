#include "vtkLabShadowMaps.h"

#include "LabShaderCode.h" // paddedShadowUniforms
#include "vtkLabShading.h"

#include <vtkActor.h>
#include <vtkAssembly.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkInformation.h>
#include <vtkInformationObjectBaseKey.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLState.h>
#include <vtkPropCollection.h>
#include <vtkRenderState.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkLabShadowMaps);

namespace
{
using lablight::LightParameters;

// The renderer's visible actors and assemblies: what casts shadows (the opaque ones: each
// draws in its opaque pass only, so glass and light markers cast none).
std::vector<vtkProp*> castersOf(vtkRenderer* renderer)
{
  std::vector<vtkProp*> casters;
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (prop->GetVisibility() && (vtkActor::SafeDownCast(prop) || vtkAssembly::SafeDownCast(prop)))
    {
      casters.push_back(prop);
    }
  }
  return casters;
}

void append(std::vector<double>& out, const lablight::Vec3& v)
{
  out.insert(out.end(), v.begin(), v.end());
}

vtkSmartPointer<vtkMatrix4x4> matrixOf(const lablight::Matrix& m)
{
  auto out = vtkSmartPointer<vtkMatrix4x4>::New();
  out->DeepCopy(m.data());
  return out;
}

// Column-major floats, as glUniformMatrix4fv reads them.
void appendColumnMajor(std::vector<float>& out, const lablight::Matrix& m)
{
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      out.push_back(float(m[r * 4 + c]));
    }
  }
}
}

vtkLabShadowMaps::vtkLabShadowMaps() = default;

vtkLabShadowMaps::~vtkLabShadowMaps()
{
  if (this->Framebuffer)
  {
    this->Framebuffer->Delete();
  }
}

void vtkLabShadowMaps::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Settings.resolution << "\n";
  os << indent << "Kernel: " << this->Settings.kernel << "\n";
  os << indent << "Maps: " << this->Layout.maps.size() << "\n";
}

vtkLabShadowMaps* vtkLabShadowMaps::Of(vtkRenderer* renderer)
{
  vtkInformation* info = renderer->GetInformation();
  if (auto* maps = vtkLabShadowMaps::SafeDownCast(info->Get(vtkLabShading::SHADOW_MAPS())))
  {
    return maps;
  }
  vtkNew<vtkLabShadowMaps> maps;
  info->Set(vtkLabShading::SHADOW_MAPS(), maps);
  vtkNew<vtkCallbackCommand> end;
  end->SetClientData(maps.Get());
  end->SetCallback([](vtkObject*, unsigned long, void* maps, void*) { static_cast<vtkLabShadowMaps*>(maps)->EndFrame(); });
  renderer->AddObserver(vtkCommand::EndEvent, end);
  return maps;
}

void vtkLabShadowMaps::SetSettings(const lablight::ShadowSettings& settings)
{
  this->Settings.resolution = std::clamp(settings.resolution, 16, 16384);
  this->Settings.kernel = std::clamp(settings.kernel | 1, 1, 7);
}

bool vtkLabShadowMaps::Update(vtkRenderer* renderer)
{
  if (this->InDraw || this->UpdatedThisFrame)
  {
    return false;
  }
  this->UpdatedThisFrame = true;
  // Called before the renderer updates them (at its start, for attached shading): the lights
  // that follow the camera, and the lighting VTK's shaders are written for, as this frame's.
  renderer->UpdateLightsGeometryToFollowCamera();
  if (auto* openGL = vtkOpenGLRenderer::SafeDownCast(renderer))
  {
    openGL->UpdateLights();
  }
  const lablight::LightRig world = lablight::worldSpaceLights(renderer);
  std::vector<LightParameters> lights(world.shadowMaps);
  for (const auto* kind : { &world.directional, &world.point, &world.spot })
  {
    for (const LightParameters& light : *kind)
    {
      if (light.shadowMap >= 0)
      {
        lights[light.shadowMap] = light;
      }
    }
  }
  if (lights.empty())
  {
    this->Layout = {};
    this->DrawnFor.clear();
    return false;
  }
  std::array<double, 6> bounds;
  renderer->ComputeVisiblePropBounds(bounds.data());
  if (!(bounds[0] <= bounds[1]))
  {
    bounds = { -1, 1, -1, 1, -1, 1 }; // nothing to see: any maps will do
  }
  // What the maps depend on: not the camera.
  const std::vector<vtkProp*> casters = castersOf(renderer);
  const auto dependsOn = [&]
  {
    std::vector<double> on{ double(this->Settings.resolution), double(this->Settings.kernel) };
    on.insert(on.end(), bounds.begin(), bounds.end());
    for (const LightParameters& light : lights)
    {
      on.insert(on.end(), { double(light.type), light.innerCone, light.outerCone });
      append(on, light.position);
      append(on, light.direction);
    }
    for (vtkProp* caster : casters)
    {
      on.insert(on.end(), { double(reinterpret_cast<uintptr_t>(caster)), double(caster->GetRedrawMTime()) });
    }
    return on;
  };
  const std::vector<double> drawnFor = dependsOn();
  if (drawnFor == this->DrawnFor && this->Atlas->GetHandle())
  {
    return false;
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  this->Layout = lablight::layShadowMaps(lights, bounds, this->Settings.resolution, this->Settings.kernel / 2 + 1,
    vtkTextureObject::GetMaximumTextureSize(window));
  this->Draw(renderer, casters);
  this->DrawnFor = dependsOn(); // drawing lists this pass in the props' keys, which they count as a change
  ++this->Draws;
  return true;
}

void vtkLabShadowMaps::Draw(vtkRenderer* renderer, const std::vector<vtkProp*>& casters)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  const auto [width, height] = this->Layout.atlasSize;
  if (!this->Atlas->GetHandle() || int(this->Atlas->GetWidth()) != width || int(this->Atlas->GetHeight()) != height)
  {
    this->Atlas->ReleaseGraphicsResources(window);
    this->Atlas->SetContext(window);
    this->Atlas->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Atlas->SetWrapT(vtkTextureObject::ClampToEdge);
    // Linear filtering of a compared depth texture: each tap of the filter is itself a
    // bilinear mix of four comparisons.
    this->Atlas->SetMinificationFilter(vtkTextureObject::Linear);
    this->Atlas->SetMagnificationFilter(vtkTextureObject::Linear);
    this->Atlas->SetDepthTextureCompare(true);
    this->Atlas->SetDepthTextureCompareFunction(vtkTextureObject::Lequal);
    this->Atlas->AllocateDepth(width, height, vtkTextureObject::Float32);
  }
  if (!this->Framebuffer)
  {
    this->Framebuffer = vtkOpenGLFramebufferObject::New();
    this->Framebuffer->SetContext(window);
  }
  state->PushFramebufferBindings();
  this->Framebuffer->Bind();
  this->Framebuffer->AddDepthAttachment(this->Atlas);
  state->vtkglDrawBuffer(GL_NONE);
  state->vtkglReadBuffer(GL_NONE);
  {
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglScissor scissor(state);
    vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    state->vtkglDepthFunc(GL_LEQUAL);
    state->vtkglClearDepth(1.0);

    vtkSmartPointer<vtkCamera> sceneCamera = renderer->GetActiveCamera();
    std::vector<vtkProp*> drawn = casters;
    vtkRenderState props(renderer);
    props.SetPropArrayAndCount(drawn.data(), int(drawn.size()));
    this->PreRender(&props); // lists this pass among the props' render passes
    this->InDraw = true;
    vtkNew<vtkOpenGLCamera> lightCamera;
    for (const lablight::ShadowMap& map : this->Layout.maps)
    {
      for (const lablight::ShadowView& view : map.views)
      {
        lightCamera->SetPosition(view.eye.data());
        lightCamera->SetFocalPoint(view.focal.data());
        lightCamera->SetViewUp(view.up.data());
        lightCamera->SetParallelProjection(view.parallel);
        lightCamera->SetClippingRange(view.nearZ, view.farZ);
        lightCamera->SetExplicitProjectionTransformMatrix(matrixOf(view.projection));
        lightCamera->UseExplicitProjectionTransformMatrixOn();
        renderer->SetActiveCamera(lightCamera);
        const auto [x, y, side] = view.tile;
        state->vtkglViewport(x, y, side, side);
        state->vtkglScissor(x, y, side, side);
        state->vtkglClear(GL_DEPTH_BUFFER_BIT);
        for (vtkProp* prop : drawn)
        {
          prop->RenderOpaqueGeometry(renderer);
        }
      }
    }
    this->InDraw = false;
    this->PostRender(&props);
    renderer->SetActiveCamera(sceneCamera);
  }
  state->PopFramebufferBindings();
}

const lablight::ShadowUniforms& vtkLabShadowMaps::Prepare(vtkRenderer* renderer)
{
  this->Update(renderer);
  if (!this->PreparedThisFrame)
  {
    this->FrameUniforms = lablight::paddedShadowUniforms(this->UniformsFor(renderer));
    this->PreparedThisFrame = true;
  }
  return this->FrameUniforms;
}

lablight::ShadowUniforms vtkLabShadowMaps::UniformsFor(vtkRenderer* renderer)
{
  lablight::ShadowUniforms u;
  const auto [width, height] = this->Layout.atlasSize;
  if (this->Layout.maps.empty())
  {
    return u;
  }
  this->Atlas->Activate();
  u.atlas = this->Atlas->GetTextureUnit();
  u.texel = { 1.0f / width, 1.0f / height };
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetModelViewTransformMatrix();
  vtkNew<vtkMatrix4x4> eyeToWorld;
  vtkMatrix4x4::Invert(view, eyeToWorld);
  lablight::Matrix toWorld;
  std::copy(&eyeToWorld->Element[0][0], &eyeToWorld->Element[0][0] + 16, toWorld.begin());
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      u.eyeToWorld[c * 3 + r] = float(toWorld[r * 4 + c]);
    }
  }
  // The filter's taps stay in the tile's texels, half a texel in from its edge.
  const float inset = 0.5f;
  int tile = 0;
  for (const lablight::ShadowMap& map : this->Layout.maps)
  {
    const lablight::Vec3& eye = map.views[0].eye;
    const double p[4] = { eye[0], eye[1], eye[2], 1 };
    double e[4];
    view->MultiplyPoint(p, e);
    u.positions.insert(u.positions.end(), { float(e[0]), float(e[1]), float(e[2]) });
    u.maps.insert(u.maps.end(), { float(tile), float(map.texel), 0.0f, 0.0f });
    for (const lablight::ShadowView& v : map.views)
    {
      appendColumnMajor(u.matrices, lablight::multiply(lablight::atlasMatrix(v, this->Layout.atlasSize), toWorld));
      const double axis[4] = { v.focal[0] - v.eye[0], v.focal[1] - v.eye[1], v.focal[2] - v.eye[2], 0 };
      double eyeAxis[4];
      view->MultiplyPoint(axis, eyeAxis);
      const double length = std::sqrt(eyeAxis[0] * eyeAxis[0] + eyeAxis[1] * eyeAxis[1] + eyeAxis[2] * eyeAxis[2]);
      u.axes.insert(u.axes.end(), { float(eyeAxis[0] / length), float(eyeAxis[1] / length), float(eyeAxis[2] / length) });
      const auto [x, y, side] = v.tile;
      u.tiles.insert(u.tiles.end(),
        { (x + inset) / width, (y + inset) / height, (x + side - inset) / width, (y + side - inset) / height });
      ++tile;
    }
  }
  return u;
}

bool vtkLabShadowMaps::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper*, vtkProp*)
{
  // The lab's code keeps its cut-outs and skips the lighting (LabLightingImpl.glsl).
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Light::Dec", "#define LAB_SHADOW_MAP 1\n//VTK::Light::Dec");
  return true;
}

void vtkLabShadowMaps::EndFrame()
{
  this->UpdatedThisFrame = false;
  this->PreparedThisFrame = false;
  this->Atlas->Deactivate();
}

void vtkLabShadowMaps::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Atlas->ReleaseGraphicsResources(window);
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
  }
  this->DrawnFor.clear();
}
