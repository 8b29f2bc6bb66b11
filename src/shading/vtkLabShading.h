// vtkLabShading: lablight::applyLabShading (LabShading.h) for the wrapped languages, with
// the shading model as a plain number.
#ifndef vtkLabShading_h
#define vtkLabShading_h

#include "LabLightShadingModule.h"

#include <vtkObject.h>

class vtkActor;
class vtkRenderer;

class LABLIGHTSHADING_EXPORT vtkLabShading : public vtkObject
{
public:
  static vtkLabShading* New();
  vtkTypeMacro(vtkLabShading, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Model
  {
    BlinnPhong = 0,
    Phong = 1
  };

  /// Gives every actor of the renderer the lab's lighting with `model` (BlinnPhong or
  /// Phong). Returns how many actors kept another kind of mapper, unshaded by the lab.
  static int Apply(vtkRenderer* renderer, int model = BlinnPhong);
  /// The same for one actor. Returns false when its mapper is of another kind and was kept.
  static bool ApplyToActor(vtkActor* actor, int model = BlinnPhong);

  /// The lab's lighting for one actor of the renderer with its mapper kept as it is,
  /// through the actor's shader property (lablight::attachLabShading).
  static bool Attach(vtkActor* actor, vtkRenderer* renderer, int model = BlinnPhong);

protected:
  vtkLabShading() = default;
  ~vtkLabShading() override = default;

private:
  vtkLabShading(const vtkLabShading&) = delete;
  void operator=(const vtkLabShading&) = delete;
};

#endif
