// vtkLabEGLRenderWindow: headless rendering on Mesa's surfaceless EGL platform (or the
// first EGL device where that platform is missing), with no display server at all.
#ifndef vtkLabEGLRenderWindow_h
#define vtkLabEGLRenderWindow_h

#include "LabLightContextModule.h"
#include "vtkLabHeadlessRenderWindow.h"

class LABLIGHTCONTEXT_EXPORT vtkLabEGLRenderWindow : public vtkLabHeadlessRenderWindow
{
public:
  static vtkLabEGLRenderWindow* New();
  vtkTypeMacro(vtkLabEGLRenderWindow, vtkLabHeadlessRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkLabEGLRenderWindow() = default;
  ~vtkLabEGLRenderWindow() override;

  bool CreateContext(std::string& why) override;
  void DestroyContext() override;
  bool MakeContextCurrent() override;
  void ReleaseContext() override;
  bool ContextIsCurrent() override;

private:
  vtkLabEGLRenderWindow(const vtkLabEGLRenderWindow&) = delete;
  void operator=(const vtkLabEGLRenderWindow&) = delete;

  void* Display = nullptr; // EGLDisplay, kept opaque so users need no EGL headers
  void* Surface = nullptr; // a small pbuffer: VTK draws into its own framebuffers
  void* Context = nullptr;
};

#endif
