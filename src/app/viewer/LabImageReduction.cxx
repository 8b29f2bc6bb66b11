#include "LabImageReduction.h"

#include <vtkCallbackCommand.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>

namespace lablight
{
LabImageReduction::LabImageReduction(vtkRenderer* scene, vtkRenderer* overlay)
  : Scene(scene)
  , Overlay(overlay)
{
  scene->GetViewport(this->FullViewport);
  this->BeforeOverlay->SetClientData(this);
  this->BeforeOverlay->SetCallback(&LabImageReduction::stretch);
  this->Observer = overlay->AddObserver(vtkCommand::StartEvent, this->BeforeOverlay);
}

LabImageReduction::~LabImageReduction()
{
  this->Overlay->RemoveObserver(this->Observer);
  this->setFactor(1); // the copy's framebuffer is the window's to release, with its context
}

void LabImageReduction::setFactor(double factor)
{
  vtkRenderWindow* window = this->Scene->GetRenderWindow();
  if (factor <= 1 || window->GetMultiSamples() > 1)
  {
    factor = 1;
  }
  this->Factor = factor;
  const double* full = this->FullViewport;
  if (factor == 1)
  {
    this->Scene->SetViewport(full[0], full[1], full[2], full[3]);
    return;
  }
  // Whole pixels, so that the stretch maps the reduced picture's edges onto the window's.
  const int* size = window->GetSize();
  const double width = std::max(1.0, std::round(size[0] / factor));
  const double height = std::max(1.0, std::round(size[1] / factor));
  this->Scene->SetViewport(0, 0, width / size[0], height / size[1]);
}

void LabImageReduction::stretch(vtkObject*, unsigned long, void* self, void*)
{
  static_cast<LabImageReduction*>(self)->stretchNow();
}

void LabImageReduction::stretchNow()
{
  if (this->Factor == 1)
  {
    return;
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(this->Scene->GetRenderWindow());
  vtkOpenGLFramebufferObject* frame = window ? window->GetRenderFramebuffer() : nullptr;
  if (!frame)
  {
    return;
  }
  const int* size = window->GetSize();
  const int* drawn = this->Scene->GetSize();
  if (!this->Copy)
  {
    this->Copy = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Copy->SetContext(window);
    this->Copy->PopulateFramebuffer(size[0], size[1], true, 1, VTK_UNSIGNED_CHAR, false, 0, 0);
  }
  else
  {
    this->Copy->Resize(size[0], size[1]);
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST); // a blit is clipped by the scissor box, left at the reduced viewport
  state->PushFramebufferBindings();
  // Out of the frame first: a blit's source and destination may not overlap.
  frame->Bind(GL_READ_FRAMEBUFFER);
  frame->ActivateReadBuffer(0);
  this->Copy->Bind(GL_DRAW_FRAMEBUFFER);
  this->Copy->ActivateDrawBuffer(0);
  state->vtkglBlitFramebuffer(
    0, 0, drawn[0], drawn[1], 0, 0, drawn[0], drawn[1], GL_COLOR_BUFFER_BIT, GL_NEAREST);
  this->Copy->Bind(GL_READ_FRAMEBUFFER);
  this->Copy->ActivateReadBuffer(0);
  frame->Bind(GL_DRAW_FRAMEBUFFER);
  frame->ActivateDrawBuffer(0);
  state->vtkglBlitFramebuffer(0, 0, drawn[0], drawn[1], 0, 0, size[0], size[1], GL_COLOR_BUFFER_BIT, GL_LINEAR);
  state->PopFramebufferBindings();
}
}
