// vtkLabOutputWindow: VTK's messages as lablight prints its own, one line each. Errors
// always; warnings and other text only with --verbose, where errors come out whole.
#ifndef vtkLabOutputWindow_h
#define vtkLabOutputWindow_h

#include <vtkOutputWindow.h>

#include <string>
#include <vector>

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

  /// Where errors go instead of stderr, one line each, while a file is read (null: stderr);
  /// and where warnings go besides (readers report some failures as warnings).
  void SetCapture(std::vector<std::string>* errors, std::vector<std::string>* warnings)
  {
    this->Capture = errors;
    this->CaptureWarnings = warnings;
  }

  void DisplayText(const char* text) override;

  /// VTK's message as one line: "vtkClass: what" (or its first line of text).
  static std::string OneLine(const std::string& text);

protected:
  vtkLabOutputWindow() = default;
  ~vtkLabOutputWindow() override = default;

private:
  vtkLabOutputWindow(const vtkLabOutputWindow&) = delete;
  void operator=(const vtkLabOutputWindow&) = delete;

  bool Verbose = false;
  std::vector<std::string>* Capture = nullptr;
  std::vector<std::string>* CaptureWarnings = nullptr;
};

#endif
