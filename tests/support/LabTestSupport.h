// Shared helpers of the rendering tests: the backend under test, grabbing pixels, and
// reading and comparing images.
#ifndef LabTestSupport_h
#define LabTestSupport_h

#include "LabBackend.h"

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkRenderWindow;

namespace labtest
{
/// The backend named by LABLIGHT_TEST_BACKEND (egl when unset); ctest runs each
/// rendering test once per backend (tests/CMakeLists.txt).
lablight::Backend backendUnderTest();

/// An offscreen window of that backend and size; fails the test when it cannot start.
vtkSmartPointer<vtkRenderWindow> startWindow(int width, int height);

/// 8-bit RGB pixels, row 0 at the top (as in a PNG).
struct Image
{
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  const std::uint8_t* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

/// Renders the window and reads back what it shows.
Image grab(vtkRenderWindow* window);
Image readPng(const std::string& path);
void writePng(const Image& image, const std::string& path);

/// The largest difference of any channel of any pixel (images of one size).
int maxChannelDifference(const Image& a, const Image& b);
/// The fraction of pixels with some channel differing by more than `tolerance`.
double fractionDifferent(const Image& a, const Image& b, int tolerance);
/// The standard deviation of the pixels' luminance: 0 for a blank image.
double luminanceDeviation(const Image& image);
/// The share of pixels that differ from the top-left one (the background, in a picture
/// that fits its scene) by more than 8 in some channel: what is drawn, whatever its colour.
double drawnShare(const Image& image);

/// Where the project's sources and build put things.
std::string sourcePath(const std::string& relative);
std::string binaryPath(const std::string& relative);
}

#endif
