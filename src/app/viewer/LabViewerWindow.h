// The viewer on a window as lablight opens it: the legend, the lab's keys on VTK's trackball
// camera, and the interactive frames while the camera moves (main.cxx, test_interactive_frames
// and bench_interaction open it the same way).
#ifndef LabViewerWindow_h
#define LabViewerWindow_h

#include "LabInteractiveFrames.h"
#include "LabViewer.h"
#include "vtkLabInteractorStyle.h"

#include <vtkNew.h>

class vtkRenderWindowInteractor;

namespace lablight
{
/// The viewer's settings from the scene's interaction parts and their defaults.
InteractionSettings interactionSettings(const InteractionSpec& spec);

class LabViewerWindow
{
public:
  /// `renderer` is in its window already; the interactor is given the style and initialized.
  LabViewerWindow(vtkRenderer* renderer, BuiltScene scene, CameraSpec camera, vtkRenderWindowInteractor* interactor,
    const InteractionSettings& settings);

  LabViewer& viewer() { return this->Viewer; }
  vtkLabInteractorStyle* style() { return this->Style; }
  LabInteractiveFrames& frames() { return this->Frames; }

private:
  LabViewer Viewer;
  vtkNew<vtkLabInteractorStyle> Style;
  LabInteractiveFrames Frames; // after the viewer: it is left first
};
}

#endif
