// The conformance suite's scenes: a small window looking down -z at the z = 0 plane from
// (0, 0, 5), drawn with VTK's shading, the lab's mapper, or the lab attached; and the
// lab's CPU reference for a pixel of that plane.
#ifndef LabFeatureScene_h
#define LabFeatureScene_h

#include "LabLightingReference.h"
#include "LabTestSupport.h"

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <glm/glm.hpp>

#include <functional>

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkRenderWindow;

namespace labtest
{
enum class Shading
{
  VTK,      // VTK's own
  Lab,      // applyLabShading: vtkLabPolyDataMapper where it can, attached elsewhere
  Attached, // attachLabShading on every actor, mappers kept
};
const char* shadingName(Shading shading);

constexpr int featureWidth = 160;
constexpr int featureHeight = 120;
constexpr double featureViewAngle = 30.0;

struct FeatureScene
{
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
};

/// A window of the backend under test with one renderer: black background, the camera at
/// (0, 0, 5) looking at the origin, no light; `build` adds the rest, then `shading` applies.
FeatureScene featureScene(Shading shading, const std::function<void(vtkRenderer*)>& build);

/// The quad -1..1 in x and y at z = 0, facing +z, with texture coordinates and, when
/// asked, point normals.
vtkSmartPointer<vtkPolyData> featureQuad(bool normals = true, int resolution = 1);
/// An actor drawing `data` with a plain vtkPolyDataMapper, Kd `kd`, Ks 1 (Specular 1), Ns 32.
vtkSmartPointer<vtkActor> featureActor(vtkPolyData* data, const glm::dvec3& kd = glm::dvec3(1.0));

/// The eye-space point of the z = 0 plane under pixel (x, y) (row 0 at the top); with a
/// parallel scale, for a parallel camera of that scale.
glm::dvec3 eyePoint(int x, int y, double parallelScale = 0);
/// A pixel's colour in 0..255.
glm::dvec3 pixel(const Image& image, int x, int y);
/// The largest channel difference between a pixel and a reference colour in 0..1, in 1/255.
double offBy(const Image& image, int x, int y, const glm::dvec3& reference);
/// The share of the quad's pixels (their centres at least a pixel inside it) within
/// `tolerance` (in 1/255) of `expected`, the colour in 0..1 at a point of the quad.
double shareOfQuadWithin(const Image& image, double tolerance, const std::function<glm::dvec3(glm::dvec3)>& expected);
}

#endif
