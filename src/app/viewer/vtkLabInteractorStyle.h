// vtkLabInteractorStyle: VTK's trackball camera with the lab's keys (LabViewer::keyHelp).
#ifndef vtkLabInteractorStyle_h
#define vtkLabInteractorStyle_h

#include <vtkInteractorStyleTrackballCamera.h>

#include <functional>
#include <iosfwd>
#include <string>

namespace lablight
{
class LabViewer;
}

class vtkLabInteractorStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkLabInteractorStyle* New();
  vtkTypeMacro(vtkLabInteractorStyle, vtkInteractorStyleTrackballCamera);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetViewer(lablight::LabViewer* viewer) { this->Viewer = viewer; }
  /// Where the saved screenshots are announced (stderr by default).
  void SetMessages(std::ostream* messages) { this->Messages = messages; }

  void OnKeyPress() override;
  void OnChar() override;

protected:
  vtkLabInteractorStyle() = default;
  ~vtkLabInteractorStyle() override = default;

private:
  vtkLabInteractorStyle(const vtkLabInteractorStyle&) = delete;
  void operator=(const vtkLabInteractorStyle&) = delete;

  /// What the key does, or nothing when it is not one of the lab's.
  std::function<void()> ActionFor(const std::string& key);

  lablight::LabViewer* Viewer = nullptr;
  std::ostream* Messages = nullptr;
};

#endif
