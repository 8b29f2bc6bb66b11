// vtkLabInteractorStyle: VTK's trackball camera with the lab's keys (LabViewer::keyHelp).
#ifndef vtkLabInteractorStyle_h
#define vtkLabInteractorStyle_h

#include <vtkInteractorStyleTrackballCamera.h>

#include <functional>
#include <iosfwd>
#include <string>

namespace lablight
{
class LabInteractiveFrames;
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

  /// Given: the camera's and the lights' moves draw interactive frames (none by default:
  /// every frame full).
  void SetFrames(lablight::LabInteractiveFrames* frames) { this->Frames = frames; }

  void OnKeyPress() override;
  void OnChar() override;

  // Each motion tells the frames first that the camera moves.
  void Rotate() override;
  void Spin() override;
  void Pan() override;
  void Dolly() override;

protected:
  vtkLabInteractorStyle() = default;
  ~vtkLabInteractorStyle() override = default;

private:
  vtkLabInteractorStyle(const vtkLabInteractorStyle&) = delete;
  void operator=(const vtkLabInteractorStyle&) = delete;

  /// What the key does, or nothing when it is not one of the lab's.
  std::function<void()> ActionFor(const std::string& key);

  /// Dolly(factor), the wheel's, is another motion.
  void Dolly(double factor) override;
  void Moved();

  lablight::LabViewer* Viewer = nullptr;
  lablight::LabInteractiveFrames* Frames = nullptr;
  std::ostream* Messages = nullptr;
};

#endif
