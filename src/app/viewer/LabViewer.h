// What the interactive keys change in a built scene: the shading model, the maps, which
// lights are on, and where the selected point light stands and how far it reaches.
#ifndef LabViewer_h
#define LabViewer_h

#include "LabSceneBuilder.h"
#include "LabShading.h"
#include "LabShadingModel.h"

#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <deque>
#include <string>

namespace lablight
{
class LabViewer
{
public:
  /// Starts from the model and maps the scene was built with.
  LabViewer(vtkRenderer* renderer, BuiltScene scene, CameraSpec camera);

  ShadingModel shading() const { return this->Model; }
  void setShading(ShadingModel model);
  bool maps() const { return this->Maps; }
  void setMaps(bool on);
  /// Shadows of every directional and spot light, or none.
  bool shadows() const { return this->Scene.shadows; }
  void setShadows(bool on);
  ColorSpace colorSpace() const { return this->Scene.colorSpace; }
  void setColorSpace(ColorSpace space);

  size_t lightCount() const { return this->Scene.lights.size(); }
  bool lightOn(size_t index) const;
  void toggleLight(size_t index); // no such light: nothing happens

  /// The selected point or spot light's index among all lights, or -1 when there is none.
  int selectedLight() const { return this->Selected; }
  void selectNextPointLight();
  /// Moves the selected point light by `steps` (each 2% of the scene's size) along X, Y, Z.
  void moveSelectedLight(double dx, double dy, double dz);
  /// Steps the selected point light's Ogre3D attenuation row (0 to 11), by range.
  void stepRange(int rows);
  /// The row in use, or -1 for custom coefficients.
  int rangeRow(size_t index) const;

  /// The data files' colouring: the next array of the first data object (after the last,
  /// none), the next colormap, the scalar bar on or off; each for every data object.
  void cycleScalars();
  void cycleColormap();
  void toggleScalarBar();
  /// What colours the first data object ("point:RTData", or "" for none).
  std::string scalars() const;
  Colormap colormap() const;
  bool scalarBar() const;
  const std::vector<BuiltData>& builtData() const { return this->Scene.data; }

  /// Back to the scene's camera.
  void resetCamera();
  /// Writes lablight-N.png in the current folder (the first N not taken); returns its name.
  std::string saveScreenshot();

  /// The legend shown in a corner: the model, the maps, and each light.
  std::string legend() const;
  static const char* keyHelp();
  /// Adds the legend and the (hidden) key help to an overlay renderer, a layer above the
  /// scene's, so that the scene's picture can be drawn smaller and stretched under them.
  void showOverlays();
  vtkRenderer* overlay() const { return this->Overlay; }
  void toggleHelp();
  bool helpShown() const;

  /// The frame rate in the legend: the mean of the last frames' times (frameDrawn).
  void toggleFrameRate();
  bool frameRateShown() const { return this->FrameRateShown; }
  void frameDrawn(double ms);
  /// Frames a second over the last frames, 0 before the first.
  double framesPerSecond() const;

private:
  void refresh(); // writes the legend again
  LabLook look() const { return { this->Model, this->Maps, this->Scene.colorSpace }; }
  // Every data object drawn with `change` applied to its look, where it fits its data.
  void relook(const std::function<void(DataLook&)>& change);

  vtkRenderer* Renderer;
  BuiltScene Scene;
  CameraSpec Camera;
  ShadingModel Model;
  bool Maps;
  std::vector<int> Rows; // per light: its Ogre3D row, -1 for custom coefficients
  int Selected = -1;
  vtkNew<vtkRenderer> Overlay;
  vtkNew<vtkTextActor> Legend;
  vtkNew<vtkTextActor> Help;
  bool FrameRateShown = false;
  std::deque<double> FrameMs; // the last frames' times
};
}

#endif
