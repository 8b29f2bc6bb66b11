// The ssim metric: Wang, Bovik, Sheikh and Simoncelli's structural similarity (IEEE TIP
// 2004) with their constants, on the luminance, through VTK's image filters.
#include "LabMetrics.h"

#include <vtkImageCast.h>
#include <vtkImageData.h>
#include <vtkImageGaussianSmooth.h>
#include <vtkImageLuminance.h>
#include <vtkImageMathematics.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

namespace lablight
{
namespace
{
constexpr double c1 = (0.01 * 255) * (0.01 * 255);
constexpr double c2 = (0.03 * 255) * (0.03 * 255);

// The luminance 0.30 R + 0.59 G + 0.11 B (vtkImageLuminance's weights), as doubles.
vtkSmartPointer<vtkImageData> luminance(vtkImageData* rgb)
{
  vtkNew<vtkImageCast> cast;
  cast->SetInputData(rgb);
  cast->SetOutputScalarTypeToDouble();
  vtkNew<vtkImageLuminance> grey;
  grey->SetInputConnection(cast->GetOutputPort());
  grey->Update();
  return grey->GetOutput();
}

vtkSmartPointer<vtkImageData> product(vtkImageData* a, vtkImageData* b)
{
  vtkNew<vtkImageMathematics> multiply;
  multiply->SetOperationToMultiply();
  multiply->SetInput1Data(a);
  multiply->SetInput2Data(b);
  multiply->Update();
  return multiply->GetOutput();
}

// The local mean under the paper's window: a Gaussian of sigma 1.5, 11x11 (radius 5).
vtkSmartPointer<vtkImageData> windowMean(vtkImageData* image)
{
  vtkNew<vtkImageGaussianSmooth> smooth;
  smooth->SetInputData(image);
  smooth->SetDimensionality(2);
  smooth->SetStandardDeviations(1.5, 1.5, 0);
  smooth->SetRadiusFactors(5.5 / 1.5, 5.5 / 1.5, 0); // VTK truncates sigma * factor to 5
  smooth->Update();
  return smooth->GetOutput();
}

const double* values(vtkImageData* image)
{
  return static_cast<const double*>(image->GetScalarPointer());
}
}

double ssimScore(vtkImageData* render, vtkImageData* baseline)
{
  const vtkSmartPointer<vtkImageData> x = luminance(render);
  const vtkSmartPointer<vtkImageData> y = luminance(baseline);
  const vtkSmartPointer<vtkImageData> meanX = windowMean(x);
  const vtkSmartPointer<vtkImageData> meanY = windowMean(y);
  const vtkSmartPointer<vtkImageData> meanXX = windowMean(product(x, x));
  const vtkSmartPointer<vtkImageData> meanYY = windowMean(product(y, y));
  const vtkSmartPointer<vtkImageData> meanXY = windowMean(product(x, y));
  const double* mx = values(meanX);
  const double* my = values(meanY);
  const double* mxx = values(meanXX);
  const double* myy = values(meanYY);
  const double* mxy = values(meanXY);
  const vtkIdType pixels = x->GetNumberOfPoints();
  double sum = 0;
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    const double varianceX = mxx[i] - mx[i] * mx[i];
    const double varianceY = myy[i] - my[i] * my[i];
    const double covariance = mxy[i] - mx[i] * my[i];
    sum += (2 * mx[i] * my[i] + c1) * (2 * covariance + c2) /
      ((mx[i] * mx[i] + my[i] * my[i] + c1) * (varianceX + varianceY + c2));
  }
  return 1 - sum / double(pixels);
}
}
