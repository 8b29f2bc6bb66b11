// The lab's shadows (lab8-lighting.md, "Shadows") against ray-cast visibility: a box over a
// quad, a box standing on it and a light beside the camera, under a directional, a spot and
// a point light, through the lab's mapper and attached, and the maps' life: drawn again only
// when a light or a caster changes, identical frames when the camera moves away and back.
#include "LabCheckerTexture.h"
#include "LabFeatureScene.h"
#include "LabLights.h"
#include "LabShading.h"
#include "vtkLabShadowMaps.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkActorCollection.h>
#include <vtkCubeSource.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>

using labtest::Image;
using labtest::Shading;
using lablight::LightParameters;

namespace
{
constexpr int width = 320;
constexpr int height = 240;
constexpr double tolerance = 3.0; // in 1/255
const glm::dvec3 groundKd(0.8, 0.8, 0.8);
const glm::dvec3 boxKd(0.9, 0.55, 0.3);
constexpr double ks = 0.5;

// The scene: the 8 x 8 quad at y = 0 and a 2 x 1 x 2 box whose base is at `boxBase`.
struct Box
{
  glm::dvec3 lo, hi;
};

Box boxAt(double base, double x = 0)
{
  return { { x - 1, base, -1 }, { x + 1, base + 1, 1 } };
}

// Where the ray from `o` along `d` enters the box, if it does at t in (tMin, tMax).
std::optional<double> hitBox(const Box& b, const glm::dvec3& o, const glm::dvec3& d, double tMin, double tMax)
{
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(d[a]) < 1e-12)
    {
      if (o[a] < b.lo[a] || o[a] > b.hi[a])
      {
        return std::nullopt;
      }
      continue;
    }
    double t0 = (b.lo[a] - o[a]) / d[a], t1 = (b.hi[a] - o[a]) / d[a];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    tMin = std::max(tMin, t0);
    tMax = std::min(tMax, t1);
    if (tMin > tMax)
    {
      return std::nullopt;
    }
  }
  return tMin;
}

glm::dvec3 boxNormal(const Box& b, const glm::dvec3& p)
{
  glm::dvec3 n(0.0);
  double best = 1e9;
  for (int a = 0; a < 3; ++a)
  {
    for (int side = 0; side < 2; ++side)
    {
      const double d = std::abs(p[a] - (side ? b.hi[a] : b.lo[a]));
      if (d < best)
      {
        best = d;
        n = glm::dvec3(0.0);
        n[a] = side ? 1 : -1;
      }
    }
  }
  return n;
}

// What a pixel sees: a surface (0 none, 1 the quad, 2 the box), where, and which of the
// lights that cast shadows it is hidden from (bit i: light i).
struct Seen
{
  int surface = 0;
  glm::dvec3 point{ 0.0 }, normal{ 0.0 };
  unsigned hiddenFrom = 0;
};

glm::dvec3 towardsLight(const LightParameters& light, const glm::dvec3& p)
{
  if (!light.isPositional())
  {
    return -glm::normalize(glm::dvec3(light.direction[0], light.direction[1], light.direction[2]));
  }
  return glm::dvec3(light.position[0], light.position[1], light.position[2]) - p;
}

// Whether the segment from p (for a directional light, the ray) to the light passes through the box.
bool hidden(const Box& box, const LightParameters& light, const glm::dvec3& p, const glm::dvec3& n)
{
  const glm::dvec3 to = towardsLight(light, p);
  const double reach = light.isPositional() ? 1.0 : 1e9;
  return hitBox(box, p + n * 1e-7, to, 1e-9, reach).has_value();
}

struct Case
{
  LightParameters light; // casts shadows
  double boxBase = 1.0;
  glm::dvec3 eye{ 0, 7, 10 };
  int minShadowed = 0; // compared pixels in shadow at least; 0: a fiftieth of those compared
  double boxX = 0;     // the box's centre across the quad
  std::vector<LightParameters> more; // beside the light, each casting shadows or not as it says
  bool srgb = false;
};

std::vector<LightParameters> lightsOf(const Case& c)
{
  std::vector<LightParameters> lights{ c.light };
  lights[0].shadows = true;
  lights.insert(lights.end(), c.more.begin(), c.more.end());
  return lights;
}

struct Rendered
{
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  Image image;
};

vtkSmartPointer<vtkActor> actorOf(vtkPolyDataAlgorithm* source, const glm::dvec3& kd)
{
  vtkNew<vtkPolyDataNormals> normals; // the cube's faces keep their own normals
  normals->SetInputConnection(source->GetOutputPort());
  normals->SplittingOn();
  normals->SetFeatureAngle(30);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetDiffuseColor(kd.x, kd.y, kd.z);
  actor->GetProperty()->SetSpecular(ks);
  actor->GetProperty()->SetSpecularPower(32);
  return actor;
}

Rendered render(const Case& c, Shading shading, const lablight::ShadowSettings& settings = {})
{
  Rendered r;
  r.window = labtest::startWindow(width, height);
  if (!r.window)
  {
    return r;
  }
  r.renderer = vtkSmartPointer<vtkRenderer>::New();
  r.renderer->SetBackground(0, 0, 0);
  r.renderer->AutomaticLightCreationOff();
  r.window->AddRenderer(r.renderer);
  vtkNew<vtkPlaneSource> quad;
  quad->SetOrigin(-4, 0, 4);
  quad->SetPoint1(4, 0, 4);
  quad->SetPoint2(-4, 0, -4);
  vtkNew<vtkCubeSource> cube;
  const Box b = boxAt(c.boxBase, c.boxX);
  cube->SetBounds(b.lo.x, b.hi.x, b.lo.y, b.hi.y, b.lo.z, b.hi.z);
  r.renderer->AddActor(actorOf(quad, groundKd));
  r.renderer->AddActor(actorOf(cube, boxKd));
  for (const LightParameters& light : lightsOf(c))
  {
    r.renderer->AddLight(lablight::makeLight(light));
  }
  vtkCamera* camera = r.renderer->GetActiveCamera();
  camera->SetPosition(c.eye.x, c.eye.y, c.eye.z);
  camera->SetFocalPoint(0, 0.5, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(40);
  camera->SetClippingRange(1, 40);
  if (shading == Shading::Lab)
  {
    EXPECT_EQ(lablight::applyLabShading(r.renderer), 0);
  }
  else
  {
    lablight::forEachActor(r.renderer, [&](vtkActor* a) { EXPECT_TRUE(lablight::attachLabShading(a, r.renderer)); });
  }
  lablight::setShadowSettings(r.renderer, settings);
  lablight::setLabLook(r.renderer, { lablight::ShadingModel::BlinnPhong, true,
                                     c.srgb ? lablight::ColorSpace::SRGB : lablight::ColorSpace::Linear });
  r.image = labtest::grab(r.window);
  return r;
}

// The world point the camera sees through the pixel's centre.
Seen seenThrough(vtkRenderer* renderer, const Box& box, const std::vector<LightParameters>& lights, int x, int y)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> inverse;
  vtkMatrix4x4::Invert(camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1, 1), inverse);
  const double ndc[2] = { (x + 0.5) / width * 2 - 1, 1 - (y + 0.5) / height * 2 };
  double nearPoint[4] = { ndc[0], ndc[1], -1, 1 }, farPoint[4] = { ndc[0], ndc[1], 1, 1 };
  inverse->MultiplyPoint(nearPoint, nearPoint);
  inverse->MultiplyPoint(farPoint, farPoint);
  const glm::dvec3 o(nearPoint[0] / nearPoint[3], nearPoint[1] / nearPoint[3], nearPoint[2] / nearPoint[3]);
  const glm::dvec3 d =
    glm::dvec3(farPoint[0] / farPoint[3], farPoint[1] / farPoint[3], farPoint[2] / farPoint[3]) - o;
  Seen seen;
  double t = 1e9;
  if (std::abs(d.y) > 1e-12)
  {
    const double tq = -o.y / d.y;
    const glm::dvec3 p = o + d * tq;
    if (tq > 0 && std::abs(p.x) <= 4 && std::abs(p.z) <= 4)
    {
      t = tq;
      seen = { 1, p, { 0, 1, 0 }, 0 };
    }
  }
  if (auto tb = hitBox(box, o, d, 0, t))
  {
    const glm::dvec3 p = o + d * *tb;
    seen = { 2, p, boxNormal(box, p), 0 };
  }
  for (size_t i = 0; seen.surface && i < lights.size(); ++i)
  {
    seen.hiddenFrom |= lights[i].shadows && hidden(box, lights[i], seen.point, seen.normal) ? 1u << i : 0u;
  }
  return seen;
}

double decode(double c)
{
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double encode(double c)
{
  return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

// The contract's colour of what the pixel sees: a light it is hidden from gives its ambient
// term alone. Each light's share is the reference's for that light (the scenes keep each under 1).
glm::dvec3 expectedColour(
  vtkRenderer* renderer, const Seen& seen, const std::vector<LightParameters>& worldLights, bool srgb = false)
{
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetViewTransformMatrix();
  const auto eyeOf = [view](const glm::dvec3& v, double w)
  {
    const double in[4] = { v.x, v.y, v.z, w };
    double out[4];
    view->MultiplyPoint(in, out);
    return glm::dvec3(out[0], out[1], out[2]);
  };
  labref::Material material;
  material.base = seen.surface == 1 ? groundKd : boxKd;
  material.spec = glm::dvec3(ks);
  material.ns = 32;
  if (srgb)
  {
    for (glm::dvec3* c : { &material.base, &material.spec })
    {
      *c = glm::dvec3(decode(c->x), decode(c->y), decode(c->z));
    }
  }
  glm::dvec3 sum(0.0);
  for (size_t i = 0; i < worldLights.size(); ++i)
  {
    const LightParameters& world = worldLights[i];
    const glm::dvec3 colour(world.colour[0], world.colour[1], world.colour[2]);
    if (seen.hiddenFrom & (1u << i))
    {
      const double d = glm::length(towardsLight(world, seen.point));
      const lablight::Attenuation& k = world.attenuation;
      const double att = world.isPositional() ? 1 / (k.constant + k.linear * d + k.quadratic * d * d) : 1;
      sum += att * colour * world.ambient * material.base;
      continue;
    }
    LightParameters light = world;
    const glm::dvec3 position = eyeOf({ world.position[0], world.position[1], world.position[2] }, 1);
    const glm::dvec3 direction = eyeOf({ world.direction[0], world.direction[1], world.direction[2] }, 0);
    light.position = { position.x, position.y, position.z };
    light.direction = { direction.x, direction.y, direction.z };
    labref::Lights lights;
    (light.isSpot() ? lights.spot : light.isPoint() ? lights.point : lights.directional).push_back(light);
    sum += labref::shade(eyeOf(seen.point, 1), eyeOf(seen.normal, 0), material, lights, labref::Model::BlinnPhong);
  }
  sum = glm::min(sum, glm::dvec3(1.0));
  return srgb ? glm::dvec3(encode(sum.x), encode(sum.y), encode(sum.z)) : sum;
}

struct Comparison
{
  int compared = 0;
  int off = 0;       // more than the tolerance off
  int offFar = 0;    // of those, more than `band` texels from any edge of the visibility
  int shadowed = 0;  // compared pixels the light does not reach
  double worst = 0;
};

// Compares every pixel that is more than 3 pixels from a change of surface (the quad, each
// face of the box) or visibility, as the issue measured, and checks that none off lies farther than `band` map texels
// from an edge of the visibility on its surface.
Comparison compare(const Rendered& r, const Case& c, double band)
{
  const Box box = boxAt(c.boxBase, c.boxX);
  const std::vector<LightParameters> lights = lightsOf(c);
  std::vector<Seen> seen(size_t(width) * height);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      seen[size_t(y) * width + x] = seenThrough(r.renderer, box, lights, x, y);
    }
  }
  const auto cls = [&](int x, int y)
  {
    const Seen& s = seen[size_t(y) * width + x]; // a face of the box is a surface of its own
    const int face = int(std::lround(s.normal.x + 2 * s.normal.y + 4 * s.normal.z)) + 8;
    return ((s.surface * 32 + face) << lights.size()) + int(s.hiddenFrom);
  };
  const lablight::ShadowLayout& layout = vtkLabShadowMaps::Of(r.renderer)->GetLayout();
  Comparison out;
  for (int y = 3; y < height - 3; ++y)
  {
    for (int x = 3; x < width - 3; ++x)
    {
      const Seen& s = seen[size_t(y) * width + x];
      bool nearEdge = s.surface == 0;
      for (int dy = -3; dy <= 3 && !nearEdge; ++dy)
      {
        for (int dx = -3; dx <= 3 && !nearEdge; ++dx)
        {
          nearEdge = cls(x + dx, y + dy) != cls(x, y);
        }
      }
      const double error = labtest::offBy(r.image, x, y, expectedColour(r.renderer, s, lights, c.srgb));
      if (nearEdge)
      {
        continue;
      }
      ++out.compared;
      out.shadowed += s.hiddenFrom ? 1 : 0;
      out.worst = std::max(out.worst, error);
      if (error <= tolerance)
      {
        continue;
      }
      ++out.off;
      // Far from an edge: the visibility of each shadowed light is the same all round within
      // `band` texels of its map on the surface.
      bool far = true;
      for (size_t i = 0, m = 0; i < lights.size() && far; ++i)
      {
        if (!lights[i].shadows)
        {
          continue;
        }
        const LightParameters& light = lights[i];
        const double texel =
          layout.maps.at(m++).texel * (light.isPositional() ? glm::length(towardsLight(light, s.point)) : 1.0);
        const glm::dvec3 u = glm::normalize(
          glm::cross(s.normal, std::abs(s.normal.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
        const glm::dvec3 v = glm::cross(s.normal, u);
        for (int k = 0; k < 16 && far; ++k)
        {
          const double a = k * 3.14159265358979 / 8;
          const glm::dvec3 q = s.point + (u * std::cos(a) + v * std::sin(a)) * (band * texel);
          far = hidden(box, light, q, s.normal) == bool(s.hiddenFrom & (1u << i));
        }
      }
      out.offFar += far ? 1 : 0;
    }
  }
  return out;
}

LightParameters directional()
{
  return lablight::directionalLight({ 1, -1, 0.3 });
}

LightParameters spot()
{
  return lablight::spotLight({ -3, 5, 0.5 }, { 3, -5, -0.5 }, 35, 45, { 1, 0.045, 0.0075 });
}

LightParameters point()
{
  return lablight::pointLight({ 1.5, 4, 1 }, { 1, 0.045, 0.0075 });
}

// The filter's reach (half its side and half a texel of bilinear mixing) and a texel more.
constexpr double defaultBand = 1.5 + 1.0;

void expectMatches(const Case& c, Shading shading)
{
  const Rendered r = render(c, shading);
  ASSERT_TRUE(r.window);
  const Comparison result = compare(r, c, defaultBand);
  SCOPED_TRACE(labtest::shadingName(shading));
  EXPECT_GT(result.compared, width * height / 4);
  EXPECT_GT(result.shadowed, c.minShadowed ? c.minShadowed : result.compared / 50) << "the scene shows a shadow";
  EXPECT_LE(result.off, result.compared / 100)
    << result.off << " of " << result.compared << " pixels over 3/255, worst " << result.worst;
  EXPECT_EQ(result.offFar, 0) << "pixels over 3/255 more than " << defaultBand << " texels from an edge";
}
}

TEST(Shadows, DirectionalLightOverAFloatingBox)
{
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    expectMatches({ directional() }, shading);
  }
}

TEST(Shadows, SpotLightOverAFloatingBox)
{
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    expectMatches({ spot() }, shading);
  }
}

TEST(Shadows, PointLightOverAFloatingBox)
{
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    expectMatches({ point() }, shading);
  }
}

TEST(Shadows, CasterTouchingItsReceiver)
{
  expectMatches({ directional(), 0.0 }, Shading::Lab);
  expectMatches({ spot(), 0.0 }, Shading::Lab);
  // Above the box: most of its shadow is under it.
  expectMatches({ point(), 0.0, { 0, 7, 10 }, 200 }, Shading::Lab);
}

TEST(Shadows, LightBesideTheCamera)
{
  LightParameters beside = lablight::pointLight({ 2.5, 6, 10 }, { 1, 0.045, 0.0075 });
  expectMatches({ beside, 1.0, { 0, 7, 10 }, 200 }, Shading::Lab); // the shadow mostly behind the box
  LightParameters below = lablight::spotLight({ -1, 0.6, 7 }, { 1, 0.2, -7 }, 30, 40, { 1, 0.045, 0.0075 });
  expectMatches({ below, 1.0, { 0, 7, 10 }, 200 }, Shading::Lab);
}

// The box near the quad's edge, its shadow partly off the quad: the maps must reach it.
TEST(Shadows, NearTheEdgeOfTheScene)
{
  for (const LightParameters& light : { directional(), spot(), point() })
  {
    expectMatches({ light, 1.0, { 0, 7, 10 }, 200, 2.8 }, Shading::Lab);
  }
}

namespace
{
// A frame of the box-over-quad scene, and the renderer's shadow maps, for the maps' life.
struct Frames
{
  Rendered scene;
  vtkLabShadowMaps* maps = nullptr;

  explicit Frames(const Case& c)
    : scene(render(c, Shading::Lab))
    , maps(scene.window ? vtkLabShadowMaps::Of(scene.renderer) : nullptr)
  {
  }
  Image draw() { return labtest::grab(this->scene.window); }
};
}

// Two frames in a row, and a frame after the camera went away and back, are identical byte for
// byte; the maps are drawn once for them all, and again only when a light or a caster changes.
TEST(Shadows, MapsAreDrawnWhenALightOrACasterChangesOnly)
{
  for (const LightParameters& light : { directional(), spot(), point() })
  {
    Frames frames({ light });
    ASSERT_TRUE(frames.scene.window);
    const Image first = frames.scene.image;
    EXPECT_EQ(frames.maps->GetDraws(), 1);
    EXPECT_EQ(labtest::maxChannelDifference(frames.draw(), first), 0) << "the same frame again";
    vtkCamera* camera = frames.scene.renderer->GetActiveCamera();
    camera->Azimuth(40);
    const Image away = frames.draw();
    EXPECT_GT(labtest::maxChannelDifference(away, first), 30) << "the camera moved";
    camera->Azimuth(-40);
    EXPECT_EQ(labtest::maxChannelDifference(frames.draw(), first), 0) << "the camera away and back";
    EXPECT_EQ(frames.maps->GetDraws(), 1) << "a moving camera reuses the maps";
    vtkLight* sceneLight = vtkLight::SafeDownCast(frames.scene.renderer->GetLights()->GetItemAsObject(0));
    double p[3];
    sceneLight->GetPosition(p);
    sceneLight->SetPosition(p[0] + 0.3, p[1], p[2]);
    frames.draw();
    EXPECT_EQ(frames.maps->GetDraws(), 2) << "a light moved";
    vtkActor* box = vtkActor::SafeDownCast(frames.scene.renderer->GetActors()->GetItemAsObject(1));
    box->AddPosition(0.2, 0, 0);
    frames.draw();
    EXPECT_EQ(frames.maps->GetDraws(), 3) << "a caster moved";
    frames.draw();
    EXPECT_EQ(frames.maps->GetDraws(), 3) << "nothing changed";
  }
}

// A cut-out texel casts no shadow: a checker quad of opaque and cut cells over the ground,
// the light straight down, the camera above: the ground under each cell (seen beside the
// quad through a slanted light) is dark under opaque cells only.
TEST(Shadows, CutOutsCastNoShadow)
{
  labtest::Checker checker;
  checker.cells = 4;
  checker.even = { 255, 255, 255 };
  checker.odd = { 255, 255, 255 };
  checker.oddAlpha = 0;
  for (Shading shading : { Shading::Lab, Shading::Attached })
  {
    vtkSmartPointer<vtkRenderWindow> window = labtest::startWindow(width, height);
    ASSERT_TRUE(window);
    vtkNew<vtkRenderer> renderer;
    renderer->AutomaticLightCreationOff();
    window->AddRenderer(renderer);
    vtkNew<vtkPlaneSource> ground;
    ground->SetOrigin(-4, 0, 4);
    ground->SetPoint1(4, 0, 4);
    ground->SetPoint2(-4, 0, -4);
    vtkNew<vtkPlaneSource> leaves; // u = (x + 1) / 2, v = (1 - z) / 2, at y = 1
    leaves->SetOrigin(-1, 1, 1);
    leaves->SetPoint1(1, 1, 1);
    leaves->SetPoint2(-1, 1, -1);
    renderer->AddActor(actorOf(ground, groundKd));
    vtkSmartPointer<vtkActor> cut = actorOf(leaves, boxKd);
    cut->GetProperty()->SetTexture("diffuseTexture", labtest::makeCheckerTexture(checker));
    cut->ForceOpaqueOn();
    renderer->AddActor(cut);
    LightParameters light = lablight::directionalLight({ 1, -1, 0 }); // the cells' shadows one unit along +x
    light.shadows = true;
    renderer->AddLight(lablight::makeLight(light));
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(1.5, 10, 0);
    camera->SetFocalPoint(1.5, 0, 0);
    camera->SetViewUp(0, 0, -1);
    camera->SetViewAngle(30);
    camera->SetClippingRange(1, 20);
    if (shading == Shading::Lab)
    {
      lablight::applyLabShading(renderer);
    }
    else
    {
      lablight::forEachActor(renderer, [&](vtkActor* a) { lablight::attachLabShading(a, renderer); });
    }
    const Image image = labtest::grab(window);
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1, 1), inverse);
    int dark = 0, lit = 0;
    for (int y = 0; y < height; y += 2)
    {
      for (int x = 0; x < width; x += 2)
      {
        // The ground point under the pixel (the camera looks straight down at y = 0, which is at NDC z of the plane).
        double ndc[4] = { (x + 0.5) / width * 2 - 1, 1 - (y + 0.5) / height * 2, 0, 1 };
        double a[4], b[4];
        ndc[2] = -1;
        inverse->MultiplyPoint(ndc, a);
        ndc[2] = 1;
        inverse->MultiplyPoint(ndc, b);
        const glm::dvec3 o(a[0] / a[3], a[1] / a[3], a[2] / a[3]);
        const glm::dvec3 d = glm::dvec3(b[0] / b[3], b[1] / b[3], b[2] / b[3]) - o;
        const glm::dvec3 p = o - d * (o.y / d.y);
        // Beside the quad, where the light passed through it at (x - 1, 1, z).
        const glm::dvec2 uv(p.x / 2, (1 - p.z) / 2);
        if (p.x < 1.05 || p.x > 1.95 || std::abs(p.z) > 0.95 || checker.nearBorder(uv, 0.15))
        {
          continue;
        }
        const bool opaque = int(std::floor(uv.x * 4) + std::floor(uv.y * 4)) % 2 == 0;
        const glm::dvec3 expected = expectedColour(renderer, { 1, p, { 0, 1, 0 }, opaque ? 1u : 0u }, { light });
        EXPECT_LE(labtest::offBy(image, x, y, expected), tolerance)
          << labtest::shadingName(shading) << " at " << x << ", " << y << (opaque ? " under an opaque cell" : " under a cut cell");
        (opaque ? dark : lit)++;
      }
    }
    EXPECT_GT(dark, 100);
    EXPECT_GT(lit, 100);
  }
}

// The sRGB colour space shadows alike: the ambient term alone, decoded and encoded.
TEST(Shadows, InTheSRGBColourSpace)
{
  Case c{ directional() };
  c.srgb = true;
  expectMatches(c, Shading::Lab);
  expectMatches(c, Shading::Attached);
}

// Eight shadowed lights in a frame (the most), among more point lights than the shader takes
// as uniforms (the light grid's textures then carry each light's map), and among a few.
TEST(Shadows, EightShadowedLightsInBothLightPaths)
{
  for (int points : { 3, 12 })
  {
    Case c{ lablight::directionalLight({ 1, -1, 0.3 }, { 0.3, 0.3, 0.3 }) };
    for (int i = 0; i < points; ++i)
    {
      const double a = 2 * 3.14159265358979 * i / points;
      LightParameters lamp = lablight::pointLight(
        { 3 * std::cos(a), 3.5 + 0.1 * i, 3 * std::sin(a) }, { 1, 0.09, 0.032 }, { 0.12, 0.11, 0.1 });
      lamp.shadows = i < 7; // with the directional light, eight
      c.more.push_back(lamp);
    }
    c.minShadowed = 200;
    SCOPED_TRACE(points);
    expectMatches(c, Shading::Lab);
    expectMatches(c, Shading::Attached);
  }
}

// A translucent caster (d < 1) draws in VTK's translucent pass only and casts no shadow: with
// the box at opacity 0.5 the frame is the same with the light's shadows on and off.
TEST(Shadows, TranslucentActorsCastNone)
{
  Frames frames({ directional() });
  ASSERT_TRUE(frames.scene.window);
  lablight::setShadows(frames.scene.renderer, false);
  EXPECT_GT(labtest::maxChannelDifference(frames.draw(), frames.scene.image), 30) << "the opaque box's shadow";
  vtkActor* box = vtkActor::SafeDownCast(frames.scene.renderer->GetActors()->GetItemAsObject(1));
  box->GetProperty()->SetOpacity(0.5);
  const Image without = frames.draw();
  lablight::setShadows(frames.scene.renderer, true);
  EXPECT_LE(labtest::maxChannelDifference(frames.draw(), without), 1);
}
