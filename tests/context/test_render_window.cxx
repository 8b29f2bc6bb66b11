// The render window of each backend (LABLIGHT_TEST_BACKEND) draws what VTK asks for.
#include "LabTestSupport.h"

#include <vtkActor.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

namespace
{
// A red sphere, lit head-on, over a blue background, filling the middle of the view.
vtkSmartPointer<vtkRenderer> sphereScene()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1, 0, 0);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 1);
  renderer->ResetCamera();
  return renderer;
}

void expectSphere(const labtest::Image& image)
{
  const std::uint8_t* corner = image.at(1, 1);
  EXPECT_EQ(corner[0], 0);
  EXPECT_EQ(corner[1], 0);
  EXPECT_EQ(corner[2], 255) << "the background is not blue";
  const std::uint8_t* centre = image.at(image.width / 2, image.height / 2);
  EXPECT_GT(centre[0], 200) << "the sphere's lit centre is not red";
  EXPECT_LT(centre[2], 60);
  // Red on blue differs little in luminance; a blank image has a deviation of 0.
  EXPECT_GT(labtest::luminanceDeviation(image), 3.0) << "the image is blank";
}

// The sphere, in an image of exactly width x height.
void expectSphereOfSize(const labtest::Image& image, int width, int height)
{
  ASSERT_EQ(image.width, width);
  ASSERT_EQ(image.height, height);
  expectSphere(image);
}

// A window of the backend under test showing the sphere scene; null when it cannot start.
vtkSmartPointer<vtkRenderWindow> sphereWindow(int width, int height)
{
  auto window = labtest::startWindow(width, height);
  if (window)
  {
    window->AddRenderer(sphereScene());
  }
  return window;
}
}

TEST(RenderWindow, DrawsASphereAtTheRequestedSize)
{
  auto window = sphereWindow(320, 240);
  ASSERT_TRUE(window);
  expectSphereOfSize(labtest::grab(window), 320, 240);
}

TEST(RenderWindow, FollowsAResize)
{
  auto window = sphereWindow(200, 100);
  ASSERT_TRUE(window);
  labtest::Image first = labtest::grab(window);
  window->SetSize(300, 280);
  EXPECT_EQ(first.width, 200);
  EXPECT_EQ(first.height, 100);
  expectSphereOfSize(labtest::grab(window), 300, 280);
}

TEST(RenderWindow, RendersAgainAfterAnotherWindowClosed)
{
  {
    auto first = sphereWindow(64, 64);
    ASSERT_TRUE(first);
    labtest::grab(first);
  }
  auto window = sphereWindow(128, 128);
  ASSERT_TRUE(window);
  expectSphere(labtest::grab(window));
}

// Under X (the only process where a display exists), EGL must also work in the same
// process, beside a GLX window, and agree with it.
TEST(RenderWindow, EGLWorksBesideX)
{
  if (labtest::backendUnderTest() != lablight::Backend::X)
  {
    return; // only the x run has both; the egl run covers EGL alone
  }
  auto x = sphereWindow(160, 120);
  ASSERT_TRUE(x);
  labtest::Image fromX = labtest::grab(x);
  lablight::RenderWindowStart egl = lablight::startRenderWindow(lablight::Backend::EGL, false);
  ASSERT_TRUE(egl.window) << egl.error;
  egl.window->SetSize(160, 120);
  egl.window->AddRenderer(sphereScene());
  labtest::Image fromEGL = labtest::grab(egl.window);
  expectSphere(fromEGL);
  EXPECT_LE(labtest::maxChannelDifference(fromX, fromEGL), 2);
  egl.window->ReleaseCurrent(); // and the EGL context lets go before GLX takes over again
  expectSphere(labtest::grab(x));
}
