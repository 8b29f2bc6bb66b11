#include "LabSnapshot.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

namespace lablight
{
vtkSmartPointer<vtkImageData> snapshot(vtkRenderWindow* window)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> pixels;
  pixels->SetInput(window);
  pixels->SetInputBufferTypeToRGB();
  pixels->ReadFrontBufferOff(); // the frame just rendered, whatever the window's blit mode
  pixels->ShouldRerenderOff();  // that frame: a second one would hide what the first got wrong
  pixels->Update();
  vtkSmartPointer<vtkImageData> image = pixels->GetOutput();
  return image;
}
}
