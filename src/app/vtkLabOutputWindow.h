// vtkLabOutputWindow: VTK's messages as lablight prints its own, one line each. Errors
// always; warnings and other text only with --verbose, where errors come out whole.
#ifndef vtkLabOutputWindow_h
#define vtkLabOutputWindow_h

#include <vtkOutputWindow.h>

class vtkLabOutputWindow : public vtkOutputWindow
{
public:
  static vtkLabOutputWindow* New();
  vtkTypeMacro(vtkLabOutputWindow, vtkOutputWindow);

  /// Makes this the output window of the process, and silences VTK's logger on stderr.
  static void Install(bool verbose);

  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Whether warnings and other text are shown, and errors whole (--verbose).
  vtkSetMacro(Verbose, bool);
  vtkGetMacro(Verbose, bool);

  void DisplayText(const char* text) override;

protected:
  vtkLabOutputWindow() = default;
  ~vtkLabOutputWindow() override = default;

private:
  vtkLabOutputWindow(const vtkLabOutputWindow&) = delete;
  void operator=(const vtkLabOutputWindow&) = delete;

  bool Verbose = false;
};

#endif
