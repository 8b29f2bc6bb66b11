// vtkLabOSMesaRenderWindow: headless rendering on an OSMesa core-profile context.
// OSMesa's gl* must win over glvnd's, so libOSMesa has to be preloaded into the process
// (lablight::restartWithOSMesa does that for a program); it is never linked.
#ifndef vtkLabOSMesaRenderWindow_h
#define vtkLabOSMesaRenderWindow_h

#include "LabLightContextModule.h"
#include "vtkLabHeadlessRenderWindow.h"

#include <vector>

class LABLIGHTCONTEXT_EXPORT vtkLabOSMesaRenderWindow : public vtkLabHeadlessRenderWindow
{
public:
  static vtkLabOSMesaRenderWindow* New();
  vtkTypeMacro(vtkLabOSMesaRenderWindow, vtkLabHeadlessRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkLabOSMesaRenderWindow() = default;
  ~vtkLabOSMesaRenderWindow() override;

  bool CreateContext(std::string& why) override;
  void DestroyContext() override;
  bool MakeContextCurrent() override;
  void ReleaseContext() override;
  bool ContextIsCurrent() override;
  void ResizeContext(int width, int height) override;

private:
  vtkLabOSMesaRenderWindow(const vtkLabOSMesaRenderWindow&) = delete;
  void operator=(const vtkLabOSMesaRenderWindow&) = delete;

  bool Bind();

  void* Context = nullptr;           // OSMesaContext
  std::vector<unsigned char> Buffer; // OSMesa's colour buffer, RGBA8
  int BufferSize[2] = { 0, 0 };
};

#endif
