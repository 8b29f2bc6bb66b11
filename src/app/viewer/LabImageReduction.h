// Fewer pixels while the camera moves: the scene's renderer draws into the lower left
// 1/factor of the window, and its picture is stretched (linear filtering) over the whole
// window before the overlay renderer (the legend, a layer above) draws, so that the text
// stays sharp.
#ifndef LabImageReduction_h
#define LabImageReduction_h

#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkCallbackCommand;
class vtkObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkRenderer;

namespace lablight
{
class LabImageReduction
{
public:
  /// `scene` is reduced; `overlay` (a higher layer of the same window) draws over its stretched picture.
  LabImageReduction(vtkRenderer* scene, vtkRenderer* overlay);
  ~LabImageReduction();
  LabImageReduction(const LabImageReduction&) = delete;
  LabImageReduction& operator=(const LabImageReduction&) = delete;

  /// The next frames are drawn at 1/factor of the window's width and height (1: the full
  /// window, the scene's viewport as it was). Multisampled windows keep the full size: a
  /// multisampled framebuffer cannot be stretched into.
  void setFactor(double factor);
  double factor() const { return this->Factor; }

private:
  static void stretch(vtkObject* caller, unsigned long event, void* self, void* data);
  void stretchNow();

  vtkRenderer* Scene;
  vtkRenderer* Overlay;
  double Factor = 1;
  double FullViewport[4];
  vtkNew<vtkCallbackCommand> BeforeOverlay;
  unsigned long Observer = 0;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Copy; // the reduced picture, moved out of the way of its stretch
};
}

#endif
