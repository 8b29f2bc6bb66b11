// Lighter copies of a scene's large meshes, drawn in their place while the camera moves:
// vtkQuadricClustering in a thread of its own, started once at load, then normals again
// (the clustering keeps none, nor texture coordinates or scalars: the copies are drawn in
// their actors' flat colours and material).
#ifndef LabDecimatedCopies_h
#define LabDecimatedCopies_h

#include <vtkSmartPointer.h>

#include <future>
#include <vector>

class vtkActor;
class vtkLabPolyDataMapper;
class vtkPolyData;
class vtkRenderer;

namespace lablight
{
class LabDecimatedCopies
{
public:
  /// Meshes of at least this many triangles get a copy.
  static constexpr long long defaultMinTriangles = 100000;
  /// Each copy's clustering grid has this many bins along the mesh's longest side (a flat
  /// mesh about 2 x 100^2 triangles, a sphere about 2 pi 100^2).
  static constexpr int binsAlongLongestSide = 100;

  /// Starts the copies of the renderer's lab-shaded meshes of at least `minTriangles`.
  explicit LabDecimatedCopies(vtkRenderer* renderer, long long minTriangles = defaultMinTriangles);
  ~LabDecimatedCopies();
  LabDecimatedCopies(const LabDecimatedCopies&) = delete;
  LabDecimatedCopies& operator=(const LabDecimatedCopies&) = delete;

  /// How many meshes get a copy (0: there is nothing to swap).
  size_t count() const { return this->Meshes.size(); }
  /// True once every copy is made.
  bool ready();
  /// Swaps the copies in (true, once ready) or the full meshes back (false).
  void use(bool decimated);
  bool inUse() const { return this->InUse; }
  /// The copy's mapper, once ready (null before), for the mesh of index i.
  vtkLabPolyDataMapper* copyMapper(size_t i) const;
  vtkActor* actor(size_t i) const;

private:
  struct Mesh
  {
    vtkSmartPointer<vtkActor> actor;
    vtkSmartPointer<vtkLabPolyDataMapper> full;
    vtkSmartPointer<vtkLabPolyDataMapper> copy; // made on the main thread once the clustering is done
  };
  std::vector<Mesh> Meshes;
  std::future<std::vector<vtkSmartPointer<vtkPolyData>>> Clustered;
  bool Ready = false;
  bool InUse = false;
};
}

#endif
