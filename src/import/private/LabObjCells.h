// The connectivity of one cell type of a mesh, written straight into the arrays
// vtkCellArray keeps (no copy, no per-cell call).
#ifndef LabObjCells_h
#define LabObjCells_h

#include "LabHugePages.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>

#include <cstdint>

namespace lablight::obj
{
/// Connectivity of one cell type, written straight into the arrays vtkCellArray keeps.
struct CellsOut
{
  vtkNew<vtkTypeInt32Array> offsets;
  vtkNew<vtkTypeInt32Array> connectivity;
  std::int32_t* offset = nullptr;
  std::int32_t* id = nullptr;
  std::int32_t written = 0;

  void allocate(vtkIdType cells, vtkIdType ids)
  {
    setNumberOfValues(this->offsets.Get(), cells + 1);
    setNumberOfValues(this->connectivity.Get(), ids);
    this->offset = this->offsets->GetPointer(0);
    this->id = this->connectivity->GetPointer(0);
    *this->offset++ = 0;
  }

  void add(std::int32_t point)
  {
    *this->id++ = point;
    ++this->written;
  }
  void endCell() { *this->offset++ = this->written; }

  vtkSmartPointer<vtkCellArray> cells()
  {
    auto array = vtkSmartPointer<vtkCellArray>::New();
    array->SetData(this->offsets, this->connectivity);
    return array;
  }
};
}

#endif
