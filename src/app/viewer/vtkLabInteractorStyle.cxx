#include "vtkLabInteractorStyle.h"

#include "LabInteractiveFrames.h"
#include "LabViewer.h"

#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include <iostream>

vtkStandardNewMacro(vtkLabInteractorStyle);

void vtkLabInteractorStyle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Viewer: " << static_cast<const void*>(this->Viewer) << "\n";
  os << indent << "Messages: " << (this->Messages ? "given" : "stderr") << "\n";
  os << indent << "Frames: " << (this->Frames ? "interactive while moving" : "all full") << "\n";
}

namespace
{
std::string keyOf(vtkRenderWindowInteractor* interactor)
{
  const char* sym = interactor->GetKeySym();
  std::string key = sym ? sym : "";
  if (key.size() == 1)
  {
    key[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(key[0])));
  }
  return key;
}
}

std::function<void()> vtkLabInteractorStyle::ActionFor(const std::string& key)
{
  lablight::LabViewer& viewer = *this->Viewer;
  using lablight::ShadingModel;
  if (key == "b")
  {
    return [&viewer] {
      viewer.setShading(viewer.shading() == ShadingModel::BlinnPhong ? ShadingModel::Phong : ShadingModel::BlinnPhong);
    };
  }
  if (key == "m")
  {
    return [&viewer] { viewer.setMaps(!viewer.maps()); };
  }
  if (key == "g")
  {
    return [&viewer]
    {
      viewer.setColorSpace(
        viewer.colorSpace() == lablight::ColorSpace::SRGB ? lablight::ColorSpace::Linear : lablight::ColorSpace::SRGB);
    };
  }
  if (key == "c")
  {
    return [&viewer] { viewer.cycleScalars(); };
  }
  if (key == "k")
  {
    return [&viewer] { viewer.cycleColormap(); };
  }
  if (key == "v")
  {
    return [&viewer] { viewer.toggleScalarBar(); };
  }
  if (key == "d")
  {
    return [&viewer] { viewer.setShadows(!viewer.shadows()); };
  }
  if (key.size() == 1 && key[0] >= '1' && key[0] <= '9')
  {
    return [&viewer, key] { viewer.toggleLight(static_cast<size_t>(key[0] - '1')); };
  }
  if (key == "Tab")
  {
    return [&viewer] { viewer.selectNextPointLight(); };
  }
  if (key == "Left" || key == "Right" || key == "Up" || key == "Down")
  {
    const double dx = key == "Left" ? -1 : key == "Right" ? 1 : 0;
    const double dz = key == "Up" ? -1 : key == "Down" ? 1 : 0;
    return [&viewer, dx, dz] { viewer.moveSelectedLight(dx, 0, dz); };
  }
  if (key == "Prior" || key == "Next")
  {
    const double dy = key == "Prior" ? 1 : -1;
    return [&viewer, dy] { viewer.moveSelectedLight(0, dy, 0); };
  }
  if (key == "plus" || key == "KP_Add" || key == "equal" || key == "minus" || key == "KP_Subtract")
  {
    const int rows = key == "minus" || key == "KP_Subtract" ? -1 : 1;
    return [&viewer, rows] { viewer.stepRange(rows); };
  }
  if (key == "r")
  {
    return [&viewer] { viewer.resetCamera(); };
  }
  if (key == "s")
  {
    return [this, &viewer]
    { (this->Messages ? *this->Messages : std::cerr) << "lablight: " << viewer.saveScreenshot() << "\n"; };
  }
  if (key == "h")
  {
    return [&viewer] { viewer.toggleHelp(); };
  }
  if (key == "z")
  {
    return [&viewer] { viewer.toggleFrameRate(); };
  }
  return {};
}

namespace
{
// The keys that move a light, repeated while held: interactive frames, as the camera's.
bool movesALight(const std::string& key)
{
  for (const char* moving : { "Left", "Right", "Up", "Down", "Prior", "Next" })
  {
    if (key == moving)
    {
      return true;
    }
  }
  return false;
}
}

void vtkLabInteractorStyle::Moved()
{
  if (this->Frames)
  {
    this->Frames->moved();
  }
}

void vtkLabInteractorStyle::Rotate()
{
  this->Moved();
  this->Superclass::Rotate();
}

void vtkLabInteractorStyle::Spin()
{
  this->Moved();
  this->Superclass::Spin();
}

void vtkLabInteractorStyle::Pan()
{
  this->Moved();
  this->Superclass::Pan();
}

void vtkLabInteractorStyle::Dolly()
{
  this->Moved();
  this->Superclass::Dolly();
}

void vtkLabInteractorStyle::Dolly(double factor)
{
  this->Moved();
  this->Superclass::Dolly(factor);
}

void vtkLabInteractorStyle::OnKeyPress()
{
  if (this->Viewer)
  {
    const std::string key = keyOf(this->Interactor);
    if (auto action = this->ActionFor(key))
    {
      if (this->Frames && key == "s")
      {
        this->Frames->stillNow(); // the screenshot is the full frame
      }
      if (movesALight(key))
      {
        this->Moved();
      }
      action();
      this->Interactor->GetRenderWindow()->Render();
      return;
    }
  }
  this->Superclass::OnKeyPress();
}

void vtkLabInteractorStyle::OnChar()
{
  // VTK's own meaning of the lab's keys (s: surfaces, 3: stereo, r: reset...) gives way.
  if (!this->Viewer || !this->ActionFor(keyOf(this->Interactor)))
  {
    this->Superclass::OnChar();
  }
}
