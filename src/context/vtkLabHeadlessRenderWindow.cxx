#include "vtkLabHeadlessRenderWindow.h"

#include <vtk_glew.h>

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

// Debian's GLEW is built for GLX: glewInit() loads the OpenGL entry points, then ends in
// glxewInit(), which fails where no GLX display is current, as on these contexts (VTK then
// stops: "GLEW could not be initialized"). The window takes that one failure itself, whichever
// glxewInit the dynamic linker bound first (Python's `import vtk` binds GLEW's own before
// LabLight is loaded); the rest is what VTK 9.1 to 9.3 do after glewInit().
void vtkLabHeadlessRenderWindow::OpenGLInitContext()
{
  this->ContextCreationTime.Modified();
  if (this->Initialized)
  {
    return;
  }
  const GLenum result = glewInit();
  this->GlewInitValid = result == GLEW_OK || result == GLEW_ERROR_NO_GLX_DISPLAY;
  if (!this->GlewInitValid || (!GLEW_VERSION_3_2 && !GLEW_VERSION_3_1))
  {
    return; // Initialize says that OpenGL 3.2 could not be initialised
  }
  this->Initialized = true;
  GLfloat lineWidths[2];
  glGetFloatv(this->LineSmoothing ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE, lineWidths);
  this->MaximumHardwareLineWidth = glGetError() == GL_NO_ERROR ? lineWidths[1] : 1.0f;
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
