#include "LabMetrics.h"

namespace lablight
{
std::optional<Metric> parseMetric(const std::string& name)
{
  for (Metric metric : { Metric::Vtk, Metric::Ssim, Metric::Pixels })
  {
    if (name == metricName(metric))
    {
      return metric;
    }
  }
  return std::nullopt;
}

const char* metricName(Metric metric)
{
  switch (metric)
  {
    case Metric::Ssim:
      return "ssim";
    case Metric::Pixels:
      return "pixels";
    case Metric::Vtk:
      break;
  }
  return "vtk";
}

double defaultThreshold(Metric metric)
{
  switch (metric)
  {
    // Each passes every 1-pixel camera shift and 2% light change measured, and fails every
    // missing map (README, Regression testing).
    case Metric::Ssim:
      return 0.12;
    case Metric::Pixels:
      return 0.15;
    case Metric::Vtk:
      break;
  }
  return 0.001;
}

double metricScore(Metric metric, vtkImageData* render, vtkImageData* baseline, int tolerance)
{
  switch (metric)
  {
    case Metric::Ssim:
      return ssimScore(render, baseline);
    case Metric::Pixels:
      return pixelsScore(render, baseline, tolerance);
    case Metric::Vtk:
      break;
  }
  return vtkDifferenceScore(render, baseline);
}
}
