#include "LabInteractiveFrames.h"

#include <vtkCallbackCommand.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <limits>

namespace lablight
{
namespace
{
double msSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
}

LabInteractiveFrames::LabInteractiveFrames(
  vtkRenderWindowInteractor* interactor, vtkRenderer* scene, vtkRenderer* overlay, const InteractionSettings& settings)
  : Interactor(interactor)
  , Scene(scene)
  , Settings(settings)
  , Budget(settings.frameBudgetMs)
  , Reduction(scene, overlay)
  // No copies to make when they are off: a large model's clustering is a second of work.
  , Copies(scene, settings.decimation ? settings.minTriangles : std::numeric_limits<long long>::max())
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback(&LabInteractiveFrames::onEvent);
  vtkRenderWindow* window = scene->GetRenderWindow();
  this->StartObserver = window->AddObserver(vtkCommand::StartEvent, this->Callback);
  this->EndObserver = window->AddObserver(vtkCommand::EndEvent, this->Callback);
  this->TimerObserver = interactor->AddObserver(vtkCommand::TimerEvent, this->Callback);
}

LabInteractiveFrames::~LabInteractiveFrames()
{
  vtkRenderWindow* window = this->Scene->GetRenderWindow();
  window->RemoveObserver(this->StartObserver);
  window->RemoveObserver(this->EndObserver);
  this->Interactor->RemoveObserver(this->TimerObserver);
  if (this->Timer >= 0)
  {
    this->Interactor->DestroyTimer(this->Timer);
  }
}

void LabInteractiveFrames::onEvent(vtkObject*, unsigned long event, void* self, void* data)
{
  auto* frames = static_cast<LabInteractiveFrames*>(self);
  if (event == vtkCommand::StartEvent)
  {
    frames->beforeFrame();
  }
  else if (event == vtkCommand::EndEvent)
  {
    frames->afterFrame();
  }
  else if (event == vtkCommand::TimerEvent && data)
  {
    frames->onTimer(*static_cast<int*>(data));
  }
}

void LabInteractiveFrames::moved()
{
  this->Moving = true;
  this->LastMotion = std::chrono::steady_clock::now();
  if (this->Timer < 0)
  {
    this->arm(stillDelayMs);
  }
}

void LabInteractiveFrames::arm(int ms)
{
  this->Timer = this->Interactor->CreateOneShotTimer(static_cast<unsigned long>(ms));
}

void LabInteractiveFrames::onTimer(int id)
{
  if (id != this->Timer)
  {
    return;
  }
  this->Timer = -1;
  if (!this->settle() && this->Moving) // moved since the timer was set: wait for the rest
  {
    this->arm(std::max(1, stillDelayMs - static_cast<int>(msSince(this->LastMotion))));
  }
}

bool LabInteractiveFrames::settle()
{
  if (!this->Moving || msSince(this->LastMotion) < stillDelayMs)
  {
    return false;
  }
  this->stillNow();
  return true;
}

void LabInteractiveFrames::stillNow()
{
  this->Moving = false;
  // The full meshes back before the clipping range is fitted, as --output fits it.
  this->Copies.use(false);
  this->Scene->ResetCameraClippingRange();
  this->Scene->GetRenderWindow()->Render();
}

void LabInteractiveFrames::beforeFrame()
{
  const bool reduce = this->Moving && this->Settings.imageReduction;
  this->Reduction.setFactor(reduce ? this->Budget.factor() : 1);
  this->Copies.use(this->Moving && this->Settings.decimation);
  this->LastFactor = this->Reduction.factor();
  this->LastDecimated = this->Copies.inUse();
  this->FrameStart = std::chrono::steady_clock::now();
}

void LabInteractiveFrames::afterFrame()
{
  if (auto* window = vtkOpenGLRenderWindow::SafeDownCast(this->Scene->GetRenderWindow()))
  {
    window->WaitForCompletion(); // the frame's time, not the time to queue its commands
  }
  const double ms = msSince(this->FrameStart);
  // The style finds the scene's renderer, and maps the mouse on it, at its full size.
  this->Reduction.setFactor(1);
  if (this->LastFactor > 1 || this->LastDecimated)
  {
    this->Budget.frameDrawn(this->LastFactor, ms);
  }
  else
  {
    this->Budget.stillDrawn(ms);
  }
  if (this->Observer)
  {
    this->Observer(ms);
  }
}
}
