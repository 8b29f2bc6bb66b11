#include "LabViewer.h"

#include "LabAttenuation.h"
#include "LabError.h"
#include "LabRender.h"
#include "LabShading.h"
#include "LabSnapshot.h"

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace lablight
{
namespace
{
// The Ogre3D row a light's coefficients are, or -1.
int rowOf(const vtkLight* light)
{
  double k[3];
  const_cast<vtkLight*>(light)->GetAttenuationValues(k);
  const auto& rows = attenuationPresets();
  for (size_t i = 0; i < rows.size(); ++i)
  {
    const Attenuation& a = rows[i].attenuation;
    if (a.constant == k[0] && a.linear == k[1] && a.quadratic == k[2])
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void styleText(vtkTextActor* text, int corner)
{
  text->GetTextProperty()->SetFontSize(15);
  text->GetTextProperty()->SetFontFamilyToCourier();
  text->GetTextProperty()->SetColor(0.9, 0.9, 0.85);
  text->GetTextProperty()->SetBackgroundColor(0, 0, 0);
  text->GetTextProperty()->SetBackgroundOpacity(0.55);
  text->GetTextProperty()->SetVerticalJustification(corner == 0 ? VTK_TEXT_BOTTOM : VTK_TEXT_TOP);
  text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  text->SetPosition(0.01, corner == 0 ? 0.01 : 0.99);
}
}

LabViewer::LabViewer(vtkRenderer* renderer, BuiltScene scene, CameraSpec camera)
  : Renderer(renderer)
  , Scene(std::move(scene))
  , Camera(std::move(camera))
  , Model(this->Scene.model)
  , Maps(this->Scene.maps)
{
  for (size_t i = 0; i < this->Scene.lights.size(); ++i)
  {
    this->Rows.push_back(this->Scene.specs[i].isPositional() ? rowOf(this->Scene.lights[i]) : -1);
  }
  this->selectNextPointLight();
}

void LabViewer::setShading(ShadingModel model)
{
  this->Model = model;
  setLabLook(this->Renderer, this->look());
  this->refresh();
}

void LabViewer::setMaps(bool on)
{
  this->Maps = on;
  setLabLook(this->Renderer, this->look());
  this->refresh();
}

void LabViewer::setColorSpace(ColorSpace space)
{
  this->Scene.colorSpace = space;
  setLabLook(this->Renderer, this->look());
  this->refresh();
}

void LabViewer::setShadows(bool on)
{
  this->Scene.shadows = on;
  lablight::setShadows(this->Renderer, on);
  this->refresh();
}

bool LabViewer::lightOn(size_t index) const
{
  return index < this->Scene.lights.size() && this->Scene.lights[index]->GetSwitch();
}

void LabViewer::toggleLight(size_t index)
{
  if (index >= this->Scene.lights.size())
  {
    return;
  }
  vtkLight* light = this->Scene.lights[index];
  light->SetSwitch(!light->GetSwitch());
  if (vtkActor* marker = this->Scene.markers[index])
  {
    marker->SetVisibility(light->GetSwitch());
  }
  this->refresh();
}

void LabViewer::selectNextPointLight()
{
  const int count = static_cast<int>(this->Scene.specs.size());
  for (int step = 1; step <= count; ++step)
  {
    const int candidate = (this->Selected + step + count) % count;
    if (this->Scene.specs[candidate].isPositional())
    {
      this->Selected = candidate;
      break;
    }
  }
  this->refresh();
}

void LabViewer::moveSelectedLight(double dx, double dy, double dz)
{
  if (this->Selected < 0)
  {
    return;
  }
  const double step = 0.02 * this->Scene.size;
  vtkLight* light = this->Scene.lights[this->Selected];
  double* p = light->GetPosition();
  light->SetPosition(p[0] + dx * step, p[1] + dy * step, p[2] + dz * step);
  if (this->Scene.specs[this->Selected].isSpot())
  {
    double* f = light->GetFocalPoint(); // its axis stays as it was
    light->SetFocalPoint(f[0] + dx * step, f[1] + dy * step, f[2] + dz * step);
  }
  if (vtkActor* marker = this->Scene.markers[this->Selected])
  {
    marker->SetPosition(light->GetPosition());
  }
  this->refresh();
}

void LabViewer::stepRange(int rows)
{
  if (this->Selected < 0)
  {
    return;
  }
  const int last = static_cast<int>(attenuationPresets().size()) - 1;
  int& row = this->Rows[this->Selected];
  if (row < 0) // custom coefficients: start from the row that reaches as far
  {
    double k[3];
    this->Scene.lights[this->Selected]->GetAttenuationValues(k);
    row = 0;
    while (row < last && attenuationPresets()[row].attenuation.linear > k[1])
    {
      ++row;
    }
  }
  else
  {
    row = std::max(0, std::min(last, row + rows));
  }
  const Attenuation& a = attenuationPresets()[row].attenuation;
  this->Scene.lights[this->Selected]->SetAttenuationValues(a.constant, a.linear, a.quadratic);
  this->refresh();
}

int LabViewer::rangeRow(size_t index) const
{
  return index < this->Rows.size() ? this->Rows[index] : -1;
}

void LabViewer::resetCamera()
{
  placeCamera(this->Camera, this->Renderer);
  this->refresh();
}

std::string LabViewer::saveScreenshot()
{
  std::string name;
  for (int n = 1;; ++n)
  {
    name = "lablight-" + std::to_string(n) + ".png";
    std::error_code error;
    if (!std::filesystem::exists(name, error))
    {
      break;
    }
  }
  const std::string why = writePngFile(name, snapshot(this->Renderer->GetRenderWindow()));
  return why.empty() ? name : why;
}

std::string LabViewer::legend() const
{
  std::ostringstream text;
  text << shadingModelName(this->Model) << ", maps " << (this->Maps ? "on" : "off")
       << (this->Scene.shadows ? ", shadows" : "") << (this->Scene.colorSpace == ColorSpace::SRGB ? ", sRGB" : "");
  for (size_t i = 0; i < this->Scene.lights.size(); ++i)
  {
    const LightParameters& spec = this->Scene.specs[i];
    text << "\n"
         << (static_cast<int>(i) == this->Selected ? '>' : ' ') << (i + 1) << ' '
         << (spec.isSpot()       ? "spot"
                : spec.isPoint() ? "point"
                                 : "directional")
         << (spec.followCamera ? " (camera)" : "") << (this->lightOn(i) ? "" : " off");
    if (spec.isPositional())
    {
      const int row = this->Rows[i];
      if (row >= 0)
      {
        text << ", range " << attenuationPresets()[row].range;
      }
      else
      {
        double k[3];
        this->Scene.lights[i]->GetAttenuationValues(k);
        text << ", att " << k[0] << " " << k[1] << " " << k[2];
      }
    }
  }
  if (!this->Scene.data.empty())
  {
    const std::string by = this->scalars();
    text << "\ncolour: " << (by.empty() ? std::string("none") : by + " (" + colormapName(this->colormap()) + ")");
  }
  if (this->FrameRateShown)
  {
    std::ostringstream rate;
    rate.setf(std::ios::fixed);
    rate.precision(1);
    rate << this->framesPerSecond();
    text << "\n" << (this->FrameMs.empty() ? std::string("-") : rate.str()) << " fps";
  }
  text << "\nH: keys";
  return text.str();
}

const char* LabViewer::keyHelp()
{
  return "B        Blinn-Phong / Phong\n"
         "M        maps on / off\n"
         "1-9      light i on / off\n"
         "D        shadows on / off\n"
         "G        linear / sRGB colour space\n"
         "Tab      select the next point or spot light\n"
         "arrows   move it in X and Z\n"
         "PgUp/Dn  move it in Y\n"
         "+ / -    its Ogre3D range row\n"
         "C        colour data by the next array\n"
         "K        the next colormap\n"
         "V        scalar bar on / off\n"
         "R        reset the camera\n"
         "S        save a screenshot\n"
         "Z        frames a second on / off\n"
         "H        this help\n"
         "Q        quit";
}

void LabViewer::showOverlays()
{
  styleText(this->Legend, 0);
  styleText(this->Help, 1);
  this->Help->SetInput(keyHelp());
  this->Help->SetVisibility(false);
  vtkRenderWindow* window = this->Renderer->GetRenderWindow();
  window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
  this->Overlay->SetLayer(1);
  this->Overlay->InteractiveOff(); // the mouse moves the scene's camera
  window->AddRenderer(this->Overlay);
  this->Overlay->AddActor2D(this->Legend);
  this->Overlay->AddActor2D(this->Help);
  this->Legend->SetInput(this->legend().c_str());
}

void LabViewer::toggleHelp()
{
  this->Help->SetVisibility(!this->Help->GetVisibility());
  this->refresh();
}

bool LabViewer::helpShown() const
{
  return this->Help->GetVisibility();
}

void LabViewer::toggleFrameRate()
{
  this->FrameRateShown = !this->FrameRateShown;
  this->refresh();
}

void LabViewer::frameDrawn(double ms)
{
  constexpr size_t remembered = 10; // a steady figure, still one that follows a change within a second
  this->FrameMs.push_back(ms);
  if (this->FrameMs.size() > remembered)
  {
    this->FrameMs.pop_front();
  }
  if (this->FrameRateShown)
  {
    this->refresh();
  }
}

double LabViewer::framesPerSecond() const
{
  if (this->FrameMs.empty())
  {
    return 0;
  }
  double total = 0;
  for (double ms : this->FrameMs)
  {
    total += ms;
  }
  return 1000.0 * this->FrameMs.size() / total;
}

void LabViewer::relook(const std::function<void(DataLook&)>& change)
{
  for (BuiltData& data : this->Scene.data)
  {
    DataLook look = data.look;
    change(look);
    try
    {
      rebuildData(data, look, this->Renderer, this->Model, this->Maps, this->Scene.colorSpace);
    }
    catch (const Error&) // an array another object has not: it keeps its colours
    {
    }
  }
  this->refresh();
}

void LabViewer::cycleScalars()
{
  if (this->Scene.data.empty())
  {
    return;
  }
  const std::vector<ScalarsChoice> choices = arrayChoices(this->Scene.data.front().blocks);
  const std::string current = this->scalars();
  size_t next = 0; // after none, the first
  for (size_t i = 0; i < choices.size(); ++i)
  {
    if (describeScalars(choices[i]) == current)
    {
      next = i + 1;
    }
  }
  const std::optional<ScalarsChoice> choice =
    next < choices.size() ? std::optional<ScalarsChoice>(choices[next]) : std::nullopt;
  this->relook(
    [&choice](DataLook& look)
    {
      look.scalars = choice;
      look.range.reset(); // the new array's own range
      look.scalarBar = look.scalarBar.value_or(false) && choice;
    });
}

void LabViewer::cycleColormap()
{
  const Colormap next = static_cast<Colormap>((static_cast<int>(this->colormap()) + 1) % 5);
  this->relook([next](DataLook& look) { look.colormap = next; });
}

void LabViewer::toggleScalarBar()
{
  const bool on = !this->scalarBar();
  this->relook([on](DataLook& look) { look.scalarBar = on && look.scalars; });
}

std::string LabViewer::scalars() const
{
  if (this->Scene.data.empty() || !this->Scene.data.front().look.scalars)
  {
    return {};
  }
  ScalarsChoice choice = *this->Scene.data.front().look.scalars;
  if (choice.association == ScalarsChoice::Association::Any) // named as the cycle names it
  {
    for (const ScalarsChoice& known : arrayChoices(this->Scene.data.front().blocks))
    {
      if (known.name == choice.name)
      {
        choice.association = known.association;
        break;
      }
    }
  }
  return describeScalars(choice);
}

Colormap LabViewer::colormap() const
{
  return this->Scene.data.empty() ? Colormap::Viridis
                                  : this->Scene.data.front().look.colormap.value_or(Colormap::Viridis);
}

bool LabViewer::scalarBar() const
{
  return !this->Scene.data.empty() && this->Scene.data.front().look.scalarBar.value_or(false);
}

void LabViewer::refresh()
{
  this->Legend->SetInput(this->legend().c_str());
}
}
