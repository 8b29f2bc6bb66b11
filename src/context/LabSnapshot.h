// What a render window shows, as an image.
#ifndef LabSnapshot_h
#define LabSnapshot_h

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

class vtkRenderWindow;

namespace lablight
{
/// Renders the window and reads back its pixels: 8-bit RGB, VTK's rows (bottom first).
vtkSmartPointer<vtkImageData> snapshot(vtkRenderWindow* window);
}

#endif
