#include "LabTangents.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkMath.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <vector>

namespace lablight::obj
{
void addPointTangents(vtkPolyData* mesh, bool vDown)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  std::vector<double> uSum(size_t(3 * n), 0.0), vSum(size_t(3 * n), 0.0);
  vtkCellArray* triangles = mesh->GetPolys();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (triangles->InitTraversal(); triangles->GetNextCell(count, ids);)
  {
    if (count != 3)
    {
      continue;
    }
    double p[3][3], uv[3][2];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids[k], p[k]);
      uv[k][0] = tcoords->GetComponent(ids[k], 0);
      uv[k][1] = tcoords->GetComponent(ids[k], 1);
    }
    const double e1[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double e2[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    const double du1 = uv[1][0] - uv[0][0], dv1 = uv[1][1] - uv[0][1];
    const double du2 = uv[2][0] - uv[0][0], dv2 = uv[2][1] - uv[0][1];
    const double det = du1 * dv2 - du2 * dv1;
    if (std::abs(det) < 1e-20)
    {
      continue; // no texture area: no direction of u or v
    }
    for (int k = 0; k < 3; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        uSum[size_t(3 * ids[k] + c)] += (dv2 * e1[c] - dv1 * e2[c]) / det;
        vSum[size_t(3 * ids[k] + c)] += (du1 * e2[c] - du2 * e1[c]) / det;
      }
    }
  }
  auto tangents = vtkSmartPointer<vtkFloatArray>::New();
  tangents->SetName("Tangents");
  tangents->SetNumberOfComponents(3);
  tangents->SetNumberOfTuples(n);
  auto signs = vtkSmartPointer<vtkFloatArray>::New();
  signs->SetName(bitangentSignName);
  signs->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double normal[3];
    normals->GetTuple(i, normal);
    vtkMath::Normalize(normal);
    double t[3] = { uSum[size_t(3 * i)], uSum[size_t(3 * i + 1)], uSum[size_t(3 * i + 2)] };
    const double along = vtkMath::Dot(t, normal);
    for (int c = 0; c < 3; ++c)
    {
      t[c] -= along * normal[c];
    }
    if (vtkMath::Normalize(t) < 1e-12)
    {
      double unused[3];
      vtkMath::Perpendiculars(normal, t, unused, 0);
    }
    tangents->SetTuple(i, t);
    double b[3];
    vtkMath::Cross(normal, t, b);
    const bool alongV = vtkMath::Dot(b, &vSum[size_t(3 * i)]) >= 0;
    signs->SetValue(i, alongV != vDown ? 1.0f : -1.0f);
  }
  mesh->GetPointData()->SetTangents(tangents);
  mesh->GetPointData()->AddArray(signs);
}
}
