#include "LabViewerWindow.h"

#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

namespace lablight
{
InteractionSettings interactionSettings(const InteractionSpec& spec)
{
  InteractionSettings settings;
  settings.frameBudgetMs = spec.frameBudgetMs.value_or(settings.frameBudgetMs);
  settings.imageReduction = spec.imageReduction.value_or(settings.imageReduction);
  settings.decimation = spec.decimation.value_or(settings.decimation);
  settings.fps = spec.fps.value_or(settings.fps);
  return settings;
}

namespace
{
// The legend goes on the overlay renderer, which the frames need: made before them.
LabViewer& withOverlays(LabViewer& viewer)
{
  viewer.showOverlays();
  return viewer;
}
}

LabViewerWindow::LabViewerWindow(vtkRenderer* renderer, BuiltScene scene, CameraSpec camera,
  vtkRenderWindowInteractor* interactor, const InteractionSettings& settings)
  : Viewer(renderer, std::move(scene), std::move(camera))
  , Frames(interactor, renderer, withOverlays(this->Viewer).overlay(), settings)
{
  this->Style->SetViewer(&this->Viewer);
  this->Style->SetFrames(&this->Frames);
  interactor->SetInteractorStyle(this->Style);
  interactor->SetRenderWindow(renderer->GetRenderWindow());
  interactor->Initialize();
  this->Frames.setFrameObserver([this](double ms) { this->Viewer.frameDrawn(ms); });
  if (settings.fps)
  {
    this->Viewer.toggleFrameRate();
  }
}
}
