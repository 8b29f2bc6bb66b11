#include "LabTestSupport.h"

#include "LabImageFile.h"
#include "LabReplacementChecks.h"
#include "LabSnapshot.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace
{
// A shader replacement of the lab's that missed the text of VTK's it replaces, in any test of
// the program, fails the program (LabReplacementChecks.h; at run time it is a warning).
class NoReplacementMissed : public testing::Environment
{
  void TearDown() override
  {
    for (const auto& [feature, count] : lablight::replacementCounts())
    {
      EXPECT_EQ(count.missed, 0) << "shaders lost " << feature << ": the lab's replacement missed VTK's text";
    }
  }
};
const testing::Environment* const noReplacementMissed = testing::AddGlobalTestEnvironment(new NoReplacementMissed);
}

namespace labtest
{
lablight::Backend backendUnderTest()
{
  const char* name = std::getenv("LABLIGHT_TEST_BACKEND");
  auto backend = lablight::parseBackend(name ? name : "egl");
  if (!backend)
  {
    throw std::runtime_error(std::string("LABLIGHT_TEST_BACKEND: unknown backend ") + name);
  }
  return *backend;
}

vtkSmartPointer<vtkRenderWindow> startWindow(int width, int height)
{
  lablight::RenderWindowStart start = lablight::startRenderWindow(backendUnderTest(), false);
  if (!start.window)
  {
    ADD_FAILURE() << lablight::backendName(start.backend) << " did not start: " << start.error;
    return nullptr;
  }
  start.window->SetSize(width, height);
  return start.window;
}

namespace
{
Image fromVtk(vtkImageData* data)
{
  Image image;
  int dims[3];
  data->GetDimensions(dims);
  image.width = dims[0];
  image.height = dims[1];
  image.rgb.resize(static_cast<size_t>(dims[0]) * dims[1] * 3);
  const int components = data->GetNumberOfScalarComponents();
  auto* scalars = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      // VTK's rows go upwards; a PNG's go downwards.
      const std::uint8_t* in = scalars + (static_cast<size_t>(dims[1] - 1 - y) * dims[0] + x) * components;
      std::uint8_t* out = &image.rgb[(static_cast<size_t>(y) * dims[0] + x) * 3];
      for (int c = 0; c < 3; ++c)
      {
        out[c] = in[components >= 3 ? c : 0];
      }
    }
  }
  return image;
}
}

Image grab(vtkRenderWindow* window)
{
  return fromVtk(lablight::snapshot(window));
}

Image readPng(const std::string& path)
{
  // The library's own decoder: a corrupt file is an exception, not libpng's longjmp.
  const lablight::DecodedImage decoded = lablight::decodePng(path, std::int64_t(16384) * 16384);
  if (!decoded.image)
  {
    throw std::runtime_error(path + ": not a readable PNG (" + decoded.problem + ")");
  }
  return fromVtk(decoded.image);
}

void writePng(const Image& image, const std::string& path)
{
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)
  {
    std::copy_n(image.at(0, image.height - 1 - y), image.width * 3, out + static_cast<size_t>(y) * image.width * 3);
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->Write();
}

int maxChannelDifference(const Image& a, const Image& b)
{
  int largest = 0;
  for (size_t i = 0; i < a.rgb.size() && i < b.rgb.size(); ++i)
  {
    largest = std::max(largest, std::abs(int(a.rgb[i]) - int(b.rgb[i])));
  }
  return largest;
}

double fractionDifferent(const Image& a, const Image& b, int tolerance)
{
  size_t different = 0;
  const size_t pixels = a.rgb.size() / 3;
  for (size_t p = 0; p < pixels; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(a.rgb[p * 3 + c]) - int(b.rgb[p * 3 + c])) > tolerance)
      {
        ++different;
        break;
      }
    }
  }
  return pixels ? double(different) / double(pixels) : 0.0;
}

double luminanceDeviation(const Image& image)
{
  double sum = 0;
  double squares = 0;
  const size_t pixels = image.rgb.size() / 3;
  for (size_t p = 0; p < pixels; ++p)
  {
    const double y = 0.2126 * image.rgb[p * 3] + 0.7152 * image.rgb[p * 3 + 1] + 0.0722 * image.rgb[p * 3 + 2];
    sum += y;
    squares += y * y;
  }
  if (!pixels)
  {
    return 0;
  }
  const double mean = sum / double(pixels);
  return std::sqrt(std::max(0.0, squares / double(pixels) - mean * mean));
}

double drawnShare(const Image& image)
{
  const size_t pixels = image.rgb.size() / 3;
  size_t drawn = 0;
  for (size_t p = 0; p < pixels; ++p)
  {
    bool differs = false;
    for (int c = 0; c < 3; ++c)
    {
      differs = differs || std::abs(int(image.rgb[p * 3 + c]) - int(image.rgb[c])) > 8;
    }
    drawn += differs ? 1 : 0;
  }
  return pixels ? double(drawn) / double(pixels) : 0.0;
}

std::string sourcePath(const std::string& relative)
{
  return std::string(LABLIGHT_SOURCE_DIR) + "/" + relative;
}

std::string binaryPath(const std::string& relative)
{
  return std::string(LABLIGHT_BINARY_DIR) + "/" + relative;
}
}
