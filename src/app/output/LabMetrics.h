// The ways a render is compared with its baseline (--reference-metric), each with its own
// scale: 0 for identical images, larger the more they differ.
#ifndef LabMetrics_h
#define LabMetrics_h

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>

class vtkImageData;

namespace lablight
{
enum class Metric
{
  Vtk,    // vtkImageDifference's thresholded error per pixel (LabVtkMetric.cxx)
  Ssim,   // 1 - mean SSIM of the luminance (LabSsimMetric.cxx)
  Pixels, // the fraction of pixels with a channel off by more than the tolerance (LabPixelsMetric.cxx)
};

std::optional<Metric> parseMetric(const std::string& name);
const char* metricName(Metric metric);
/// The largest score that still matches when --reference-threshold is not given, chosen
/// from the scores of the project's scenes (README, Regression testing).
double defaultThreshold(Metric metric);
/// The per-channel tolerance of the pixels metric when --reference-tolerance is not given.
constexpr int defaultTolerance = 16;

/// How a render is compared: the metric, its threshold (the largest score that still
/// matches) and the pixels metric's per-channel tolerance.
struct ReferenceSettings
{
  Metric metric = Metric::Vtk;
  double threshold = defaultThreshold(Metric::Vtk);
  int tolerance = defaultTolerance;
};

/// The score of two 8-bit RGB images of one size under the metric; `tolerance` (0 to 255)
/// is used by the pixels metric only.
double metricScore(Metric metric, vtkImageData* render, vtkImageData* baseline, int tolerance);

/// The largest of the three channels' differences of two RGB pixels.
inline int largestChannelDifference(const unsigned char* a, const unsigned char* b)
{
  return std::max({ std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2]) });
}

double vtkDifferenceScore(vtkImageData* render, vtkImageData* baseline);
double ssimScore(vtkImageData* render, vtkImageData* baseline);
double pixelsScore(vtkImageData* render, vtkImageData* baseline, int tolerance);
}

#endif
