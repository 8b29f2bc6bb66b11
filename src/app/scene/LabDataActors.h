// A data file's datasets as actors: their outer surface or isosurfaces, coloured by an array
// through a colormap (the mapped colour is the lab's Kd), with its representation and material.
#ifndef LabDataActors_h
#define LabDataActors_h

#include "LabDataLook.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkActor;
class vtkDataSet;
class vtkScalarBarActor;

namespace lablight
{
struct DataActors
{
  std::vector<vtkSmartPointer<vtkActor>> actors; // one per block
  vtkSmartPointer<vtkScalarBarActor> scalarBar;  // when the look asks for one
};

/// Every named array of the blocks, as --scalars names them: "point:NAME", then "cell:NAME".
std::vector<ScalarsChoice> arrayChoices(const std::vector<vtkSmartPointer<vtkDataSet>>& blocks);

/// The data's default material: Kd 1 (or the mapped colour), Ks 0.5, Ns 32.
constexpr double dataSpecular = 0.5;

/// Builds the actors of `path`'s blocks as `look` says; throws Error (bad input) naming the
/// file for an array it does not have (listing those it has) or a component beyond its own.
DataActors dataActors(
  const std::string& path, const std::vector<vtkSmartPointer<vtkDataSet>>& blocks, const DataLook& look);
}

#endif
