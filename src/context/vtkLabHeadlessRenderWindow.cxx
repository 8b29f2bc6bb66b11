#include "vtkLabHeadlessRenderWindow.h"

#include "LabGlewWithoutGlx.h"

vtkLabHeadlessRenderWindow::vtkLabHeadlessRenderWindow()
{
  // No default framebuffer is ever shown: VTK renders into its own framebuffer objects.
  this->SetOffScreenRendering(1);
  this->SetFrameBlitModeToNoBlit();
}

vtkLabHeadlessRenderWindow::~vtkLabHeadlessRenderWindow() = default;

void vtkLabHeadlessRenderWindow::Shutdown()
{
  if (this->HasContext)
  {
    this->Finalize();
    this->ReleaseContext();
    this->DestroyContext();
    this->HasContext = false;
  }
}

bool vtkLabHeadlessRenderWindow::Start(std::string& why)
{
  this->Initialize();
  why = this->StartError;
  return this->StartError.empty();
}

void vtkLabHeadlessRenderWindow::Initialize()
{
  if (this->Initialized || !this->StartError.empty())
  {
    return;
  }
  std::string why;
  if (!lablight::glewWithoutGlxActive(why))
  {
    this->StartError = why;
    return;
  }
  if (!this->CreateContext(why))
  {
    this->DestroyContext();
    this->StartError = why;
    return;
  }
  this->HasContext = true;
  if (!this->MakeContextCurrent())
  {
    this->StartError = "the context could not be made current";
    return;
  }
  this->OpenGLInit();
  if (!this->Initialized)
  {
    this->StartError = "VTK could not initialise OpenGL 3.2 on the context";
  }
}

void vtkLabHeadlessRenderWindow::Finalize()
{
  if (this->HasContext && this->MakeContextCurrent())
  {
    this->ReleaseGraphicsResources(this);
  }
}

void vtkLabHeadlessRenderWindow::MakeCurrent()
{
  if (this->HasContext)
  {
    this->MakeContextCurrent();
  }
}

void vtkLabHeadlessRenderWindow::ReleaseCurrent()
{
  if (this->HasContext)
  {
    this->ReleaseContext();
  }
}

bool vtkLabHeadlessRenderWindow::IsCurrent()
{
  return this->HasContext && this->ContextIsCurrent();
}

void vtkLabHeadlessRenderWindow::Render()
{
  this->Initialize();
  if (this->Initialized)
  {
    this->Superclass::Render();
  }
}

void vtkLabHeadlessRenderWindow::SetSize(int width, int height)
{
  if (width == this->Size[0] && height == this->Size[1])
  {
    return;
  }
  this->Superclass::SetSize(width, height);
  if (this->HasContext)
  {
    this->ResizeContext(width, height);
  }
}

void vtkLabHeadlessRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HasContext: " << this->HasContext << "\n";
  os << indent << "StartError: " << this->StartError << "\n";
}
