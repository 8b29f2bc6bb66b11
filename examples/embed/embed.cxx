// A plain VTK pipeline (an isosurface of vtkRTAnalyticSource) under the lab's lighting:
// one directional and two point lights, rendered headless on EGL into a PNG.
//   lablight_embed out.png
#include <LabBackend.h>
#include <LabShading.h>
#include <vtkLabLight.h>

#include <vtkActor.h>
#include <vtkContourFilter.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRTAnalyticSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <iostream>
#include <tuple>

namespace
{
vtkNew<vtkLabLight> sceneLight(double x, double y, double z, double r, double g, double b)
{
  vtkNew<vtkLabLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(x, y, z);
  light->SetColor(r, g, b);
  return light;
}
}

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::cerr << "usage: " << argv[0] << " out.png\n";
    return 2;
  }
  vtkNew<vtkRTAnalyticSource> wavelet;
  vtkNew<vtkContourFilter> isosurface;
  isosurface->SetInputConnection(wavelet->GetOutputPort());
  isosurface->SetValue(0, 160.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(isosurface->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetDiffuseColor(0.9, 0.6, 0.3);
  actor->GetProperty()->SetSpecularPower(48);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  // A directional light travels from its position towards the focal point (the origin).
  renderer->AddLight(sceneLight(-1, 1, 2, 0.6, 0.6, 0.6));
  for (const auto& [x, r, b] : { std::tuple{ -12.0, 1.0, 0.3 }, std::tuple{ 12.0, 0.3, 1.0 } })
  {
    auto light = sceneLight(x, 8, 14, r, 0.6, b);
    light->SetPositional(true);
    light->SetConeAngle(180);                        // >= 90: a point light, shining every way
    light->SetAttenuationValues(1.0, 0.022, 0.0019); // Ogre3D's row for a range of 200
    renderer->AddLight(light);
  }
  lablight::applyLabShading(renderer);
  renderer->ResetCamera();

  lablight::RenderWindowStart start = lablight::startRenderWindow(lablight::Backend::EGL, false);
  if (!start.window)
  {
    std::cerr << "EGL did not start: " << start.error << "\n";
    return 1;
  }
  start.window->SetSize(640, 480);
  start.window->AddRenderer(renderer);
  start.window->Render();
  vtkNew<vtkWindowToImageFilter> pixels;
  pixels->SetInput(start.window);
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(pixels->GetOutputPort());
  png->SetFileName(argv[1]);
  png->Write();
  return 0;
}
