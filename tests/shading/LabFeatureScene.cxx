#include "LabFeatureScene.h"

#include "LabShading.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace labtest
{
const char* shadingName(Shading shading)
{
  switch (shading)
  {
    case Shading::VTK:
      return "VTK";
    case Shading::Lab:
      return "lab";
    case Shading::Attached:
      return "attached";
  }
  return "?";
}

FeatureScene featureScene(Shading shading, const std::function<void(vtkRenderer*)>& build)
{
  FeatureScene scene;
  scene.window = startWindow(featureWidth, featureHeight);
  scene.renderer = vtkSmartPointer<vtkRenderer>::New();
  scene.renderer->SetBackground(0, 0, 0);
  scene.renderer->AutomaticLightCreationOff();
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(featureViewAngle);
  camera->SetClippingRange(0.5, 20);
  if (scene.window)
  {
    scene.window->AddRenderer(scene.renderer);
  }
  build(scene.renderer);
  if (shading == Shading::Lab)
  {
    EXPECT_EQ(lablight::applyLabShading(scene.renderer), 0) << "every actor gets the lab's shading";
  }
  else if (shading == Shading::Attached)
  {
    lablight::forEachActor(
      scene.renderer, [&scene](vtkActor* actor) { EXPECT_TRUE(lablight::attachLabShading(actor, scene.renderer)); });
  }
  return scene;
}

vtkSmartPointer<vtkPolyData> featureQuad(bool normals, int resolution)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1, -1, 0);
  plane->SetPoint1(1, -1, 0);
  plane->SetPoint2(-1, 1, 0);
  plane->SetResolution(resolution, resolution);
  plane->Update();
  auto quad = vtkSmartPointer<vtkPolyData>::New();
  quad->DeepCopy(plane->GetOutput());
  if (!normals)
  {
    quad->GetPointData()->SetNormals(nullptr);
  }
  return quad;
}

vtkSmartPointer<vtkActor> featureActor(vtkPolyData* data, const glm::dvec3& kd)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetDiffuseColor(kd.x, kd.y, kd.z);
  actor->GetProperty()->SetSpecular(1);
  actor->GetProperty()->SetSpecularPower(32);
  return actor;
}

glm::dvec3 eyePoint(int x, int y, double parallelScale)
{
  const double aspect = double(featureWidth) / featureHeight;
  const double nx = (x + 0.5) / featureWidth * 2 - 1;
  const double ny = 1 - (y + 0.5) / featureHeight * 2;
  if (parallelScale > 0)
  {
    return { nx * parallelScale * aspect, ny * parallelScale, -5 };
  }
  const double t = std::tan(glm::radians(featureViewAngle / 2));
  return glm::dvec3(nx * t * aspect, ny * t, -1) * 5.0;
}

glm::dvec3 pixel(const Image& image, int x, int y)
{
  const std::uint8_t* p = image.at(x, y);
  return { p[0], p[1], p[2] };
}

double offBy(const Image& image, int x, int y, const glm::dvec3& reference)
{
  const glm::dvec3 d = glm::abs(pixel(image, x, y) - reference * 255.0);
  return std::max({ d.x, d.y, d.z });
}

double shareOfQuadWithin(const Image& image, double tolerance, const std::function<glm::dvec3(glm::dvec3)>& expected)
{
  int inside = 0, close = 0;
  for (int y = 0; y < image.height; ++y)
  {
    for (int x = 0; x < image.width; ++x)
    {
      const glm::dvec3 p = eyePoint(x, y);
      if (std::abs(p.x) > 0.97 || std::abs(p.y) > 0.97)
      {
        continue;
      }
      ++inside;
      close += offBy(image, x, y, expected(p)) <= tolerance;
    }
  }
  return inside ? double(close) / inside : 0.0;
}
}
