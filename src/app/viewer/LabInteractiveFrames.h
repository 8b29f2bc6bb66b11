// The viewer's frames while the camera moves and once it stops (docs/interaction.md):
// between a motion and stillDelayMs after the last one, frames are interactive, with fewer
// pixels (a factor that holds the frame budget, LabFrameBudget) and the large meshes'
// decimated copies (LabDecimatedCopies); then one full frame, the one --output renders.
#ifndef LabInteractiveFrames_h
#define LabInteractiveFrames_h

#include "LabDecimatedCopies.h"
#include "LabFrameBudget.h"
#include "LabImageReduction.h"

#include <vtkNew.h>

#include <chrono>
#include <functional>

class vtkCallbackCommand;
class vtkObject;
class vtkRenderWindowInteractor;
class vtkRenderer;

namespace lablight
{
struct InteractionSettings
{
  double frameBudgetMs = 40;  // an interactive frame's aim
  bool imageReduction = true; // fewer pixels while moving
  bool decimation = true;     // the large meshes' copies while moving
  long long minTriangles = LabDecimatedCopies::defaultMinTriangles; // a mesh this large gets a copy
  bool fps = false;           // the frame rate in the legend from the start
};

class LabInteractiveFrames
{
public:
  /// The full frame comes once the camera has been still this long: drawn within the
  /// 0.3 s of the last motion wherever a full frame takes under 150 ms (lab8 on llvmpipe).
  static constexpr int stillDelayMs = 150;

  /// `scene` draws the meshes, `overlay` (a layer above, in the same window) the legend.
  LabInteractiveFrames(
    vtkRenderWindowInteractor* interactor, vtkRenderer* scene, vtkRenderer* overlay, const InteractionSettings& settings);
  ~LabInteractiveFrames();
  LabInteractiveFrames(const LabInteractiveFrames&) = delete;
  LabInteractiveFrames& operator=(const LabInteractiveFrames&) = delete;

  /// The camera (or a light) is about to move: the frames until the still one are interactive.
  void moved();
  /// The full frame now, when the last motion is at least stillDelayMs ago (the timer's
  /// call); true when it was drawn.
  bool settle();
  /// The full frame now, motion or not (before a screenshot).
  void stillNow();
  bool moving() const { return this->Moving; }

  /// Called after each frame with its time in ms, GPU included.
  void setFrameObserver(std::function<void(double ms)> observer) { this->Observer = std::move(observer); }
  /// The last frame's image reduction factor (1: the full size) and whether it drew the copies.
  double lastFactor() const { return this->LastFactor; }
  bool lastDecimated() const { return this->LastDecimated; }
  LabDecimatedCopies& copies() { return this->Copies; }
  const InteractionSettings& settings() const { return this->Settings; }

private:
  static void onEvent(vtkObject* caller, unsigned long event, void* self, void* data);
  void beforeFrame();
  void afterFrame();
  void onTimer(int id);
  void arm(int ms);

  vtkRenderWindowInteractor* Interactor;
  vtkRenderer* Scene;
  InteractionSettings Settings;
  LabFrameBudget Budget;
  LabImageReduction Reduction;
  LabDecimatedCopies Copies;
  vtkNew<vtkCallbackCommand> Callback;
  unsigned long StartObserver = 0;
  unsigned long EndObserver = 0;
  unsigned long TimerObserver = 0;
  bool Moving = false;
  int Timer = -1; // the pending still timer's id, -1 when none
  std::chrono::steady_clock::time_point LastMotion;
  std::chrono::steady_clock::time_point FrameStart;
  double LastFactor = 1;
  bool LastDecimated = false;
  std::function<void(double)> Observer;
};
}

#endif
