// vtkLabHeadlessRenderWindow: a render window over an OpenGL context that needs no
// display server. Subclasses make the context (EGL, OSMesa); this class plugs it into
// vtkGenericOpenGLRenderWindow and always renders into VTK's offscreen framebuffers.
#ifndef vtkLabHeadlessRenderWindow_h
#define vtkLabHeadlessRenderWindow_h

#include "LabLightContextModule.h"
#include <vtkGenericOpenGLRenderWindow.h>

#include <string>

class LABLIGHTCONTEXT_EXPORT vtkLabHeadlessRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  vtkTypeMacro(vtkLabHeadlessRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Makes the context and initialises VTK's OpenGL state on it. Returns false, with
  /// the reason in GetStartError(), when the context cannot start; never aborts.
  bool Start(std::string& why);
  using vtkGenericOpenGLRenderWindow::Start; // VTK's Start() stays callable beside it
  const std::string& GetStartError() const { return this->StartError; }

  void Initialize() override;
  /// VTK's, but for GLEW's GLX part: see the source.
  void OpenGLInitContext() override;
  void Finalize() override;
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  int SupportsOpenGL() override { return 1; }
  vtkTypeBool IsDirect() override { return 1; }
  void Render() override;
  void SetSize(int width, int height) override;
  using vtkGenericOpenGLRenderWindow::SetSize;

protected:
  vtkLabHeadlessRenderWindow();
  ~vtkLabHeadlessRenderWindow() override;

  /// Creates the context; on failure returns false and says why.
  virtual bool CreateContext(std::string& why) = 0;
  virtual void DestroyContext() = 0;
  virtual bool MakeContextCurrent() = 0;
  virtual void ReleaseContext() = 0;
  virtual bool ContextIsCurrent() = 0;
  /// Called when the window size changes while a context exists.
  virtual void ResizeContext(int /*width*/, int /*height*/) {}
  /// Tears the context down; subclasses call it from their destructor.
  void Shutdown();

  bool HasContext = false;
  std::string StartError;

private:
  vtkLabHeadlessRenderWindow(const vtkLabHeadlessRenderWindow&) = delete;
  void operator=(const vtkLabHeadlessRenderWindow&) = delete;
};

#endif
