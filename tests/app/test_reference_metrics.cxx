// The three --reference metrics and the difference heat map on constructed pairs whose
// answers are known: identical, one pixel shifted, a uniform 1/255 change, a blank image
// against a white one, and images of different sizes.
#include "LabReference.h"

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using lablight::Metric;

namespace
{
constexpr double c1 = 6.5025;  // (0.01 * 255)^2
constexpr double c2 = 58.5225; // (0.03 * 255)^2

using Pattern = std::function<int(int x, int y)>;

// A grey 8-bit RGB image whose every channel is pattern(x, y).
vtkSmartPointer<vtkImageData> image(int width, int height, const Pattern& pattern)
{
  auto result = vtkSmartPointer<vtkImageData>::New();
  result->SetDimensions(width, height, 1);
  result->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* rgb = static_cast<unsigned char*>(result->GetScalarPointer());
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        rgb[(y * width + x) * 3 + c] = static_cast<unsigned char>(pattern(x, y));
      }
    }
  }
  return result;
}

lablight::ReferenceComparison compare(vtkImageData* render, vtkImageData* baseline, Metric metric, int tolerance = 16)
{
  return lablight::compareImages(render, baseline, { metric, lablight::defaultThreshold(metric), tolerance });
}

// A textured image: every pixel differs from its neighbours.
int noise(int x, int y)
{
  return (x * 37 + y * 91 + x * y * 13) % 256;
}

// 1 - mean SSIM written out window by window (the paper's 11x11 Gaussian of sigma 1.5) for
// a pair that is identical within 5 pixels of the border, where SSIM is 1 however the
// border is treated: the twin of LabSsimMetric.cxx.
double ssimTwin(int width, int height, const Pattern& a, const Pattern& b)
{
  double weights[11];
  double total = 0;
  for (int i = 0; i < 11; ++i)
  {
    weights[i] = std::exp(-(i - 5) * (i - 5) / (2 * 1.5 * 1.5));
    total += weights[i];
  }
  double sum = 0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      if (x < 5 || y < 5 || x >= width - 5 || y >= height - 5)
      {
        sum += 1;
        continue;
      }
      double mx = 0, my = 0, mxx = 0, myy = 0, mxy = 0;
      for (int j = 0; j < 11; ++j)
      {
        for (int i = 0; i < 11; ++i)
        {
          const double w = weights[i] * weights[j] / (total * total);
          const double p = a(x + i - 5, y + j - 5);
          const double q = b(x + i - 5, y + j - 5);
          mx += w * p;
          my += w * q;
          mxx += w * p * p;
          myy += w * q * q;
          mxy += w * p * q;
        }
      }
      sum += (2 * mx * my + c1) * (2 * (mxy - mx * my) + c2) /
        ((mx * mx + my * my + c1) * (mxx - mx * mx + myy - my * my + c2));
    }
  }
  return 1 - sum / (double(width) * height);
}
}

TEST(ReferenceMetrics, IdenticalImagesScoreZeroAndMatch)
{
  const auto a = image(64, 48, noise);
  const auto b = image(64, 48, noise);
  for (Metric metric : { Metric::Vtk, Metric::Ssim, Metric::Pixels })
  {
    const auto result = compare(a, b, metric, 0);
    EXPECT_NEAR(result.error, 0, 1e-12) << lablight::metricName(metric);
    EXPECT_TRUE(result.matches) << lablight::metricName(metric);
    EXPECT_EQ(result.problem, "");
  }
}

TEST(ReferenceMetrics, OnePixelShiftedIsTwoPixelsForPixelsNothingForVtkAndTheWindowsLossForSsim)
{
  const Pattern before = [](int x, int y) { return x == 30 && y == 30 ? 255 : 100; };
  const Pattern after = [](int x, int y) { return x == 31 && y == 30 ? 255 : 100; };
  const auto a = image(64, 64, after);
  const auto b = image(64, 64, before);
  EXPECT_DOUBLE_EQ(compare(a, b, Metric::Pixels).error, 2.0 / (64 * 64));
  EXPECT_EQ(compare(a, b, Metric::Vtk).error, 0) << "vtkImageDifference allows a shift of up to 2 pixels";
  const double twin = ssimTwin(64, 64, after, before);
  EXPECT_GT(twin, 1e-3) << "the twin sees the change";
  EXPECT_NEAR(compare(a, b, Metric::Ssim).error, twin, 1e-9);
}

TEST(ReferenceMetrics, AUniformChangeOf1Over255CountsOnlyUnderAToleranceOf0)
{
  const auto a = image(40, 30, [](int, int) { return 129; });
  const auto b = image(40, 30, [](int, int) { return 128; });
  EXPECT_DOUBLE_EQ(compare(a, b, Metric::Pixels, 0).error, 1);
  EXPECT_DOUBLE_EQ(compare(a, b, Metric::Pixels, 1).error, 0);
  EXPECT_EQ(compare(a, b, Metric::Vtk).error, 0) << "under vtkImageDifference's threshold of 16";
  // Flat images have no variance: SSIM is the luminance term alone.
  const double ssim = (2.0 * 128 * 129 + c1) / (128.0 * 128 + 129.0 * 129 + c1);
  EXPECT_NEAR(compare(a, b, Metric::Ssim).error, 1 - ssim, 1e-9);
  EXPECT_GT(1 - ssim, 1e-5);
}

TEST(ReferenceMetrics, ABlankRenderAgainstAWhiteBaselineScoresTheMostAndMismatches)
{
  const auto blank = image(32, 32, [](int, int) { return 0; });
  const auto white = image(32, 32, [](int, int) { return 255; });
  const auto pixels = compare(blank, white, Metric::Pixels);
  EXPECT_DOUBLE_EQ(pixels.error, 1);
  EXPECT_FALSE(pixels.matches);
  const auto vtk = compare(blank, white, Metric::Vtk);
  // vtkImageDifference skips the 2-pixel border it shifts into and counts what is above its
  // threshold: 28x28 of the 32x32 pixels, each (255 - 16) / 255.
  EXPECT_NEAR(vtk.error, 28.0 * 28 * (255 - 16) / 255 / (32 * 32), 1e-9);
  EXPECT_FALSE(vtk.matches);
  const auto ssim = compare(blank, white, Metric::Ssim);
  EXPECT_NEAR(ssim.error, 1 - c1 / (255.0 * 255 + c1), 1e-9);
  EXPECT_FALSE(ssim.matches);
}

TEST(ReferenceMetrics, DifferentSizesAreAMismatchWithBothSizes)
{
  const auto a = image(64, 48, noise);
  const auto b = image(48, 64, noise);
  for (Metric metric : { Metric::Vtk, Metric::Ssim, Metric::Pixels })
  {
    const auto result = compare(a, b, metric);
    EXPECT_FALSE(result.matches);
    EXPECT_EQ(result.problem, "the render is 64x48, the baseline 48x64") << lablight::metricName(metric);
    EXPECT_EQ(result.difference, nullptr);
  }
}

TEST(ReferenceMetrics, TheThresholdIsTheLargestScoreThatMatches)
{
  const auto a = image(10, 10, [](int x, int) { return x < 3 ? 200 : 0; }); // 30 of 100 pixels differ
  const auto b = image(10, 10, [](int, int) { return 0; });
  EXPECT_TRUE(lablight::compareImages(a, b, { Metric::Pixels, 0.3, 16 }).matches);
  EXPECT_FALSE(lablight::compareImages(a, b, { Metric::Pixels, 0.29, 16 }).matches);
}

TEST(ReferenceMetrics, TheHeatMapIsTheGreyedBaselineWithTheDifferenceOverIt)
{
  const auto render = image(4, 1, [](int x, int) { return x == 0 ? 100 : x == 1 ? 101 : x == 2 ? 255 : 100; });
  const auto baseline = image(4, 1, [](int x, int) { return x == 3 ? 200 : 100; });
  const auto heat = compare(render, baseline, Metric::Vtk).difference;
  ASSERT_NE(heat, nullptr);
  const auto* rgb = static_cast<const unsigned char*>(heat->GetScalarPointer());
  const auto expect = [&](int x, int r, int g, int b)
  {
    EXPECT_EQ(rgb[x * 3], r) << "pixel " << x;
    EXPECT_EQ(rgb[x * 3 + 1], g) << "pixel " << x;
    EXPECT_EQ(rgb[x * 3 + 2], b) << "pixel " << x;
  };
  expect(0, 114, 114, 114); // the same: 64 + 100 / 2, grey
  // Off by 1: 40.2% of red (255, 1, 0) over grey 114.
  const double o1 = 0.4 + 0.6 / 255;
  expect(1, int((1 - o1) * 114 + o1 * 255 + 0.5), int((1 - o1) * 114 + o1 * 1 + 0.5), int((1 - o1) * 114 + 0.5));
  const double o155 = 0.4 + 0.6 * 155 / 255;
  expect(
    2, int((1 - o155) * 114 + o155 * 255 + 0.5), int((1 - o155) * 114 + o155 * 155 + 0.5), int((1 - o155) * 114 + 0.5));
  const double o100 = 0.4 + 0.6 * 100 / 255; // over the baseline's 200: grey 164
  expect(
    3, int((1 - o100) * 164 + o100 * 255 + 0.5), int((1 - o100) * 164 + o100 * 100 + 0.5), int((1 - o100) * 164 + 0.5));
}
