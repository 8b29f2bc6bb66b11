// The lablight program renders one image on every backend, and fails cleanly when a
// backend or an option cannot work. Runs under Xvfb; egl and osmesa runs unset DISPLAY.
#include "LabProcess.h"
#include "LabTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using labtest::runLablight;

namespace
{
const std::string model = labtest::sourcePath("data/models/sphere.obj");

std::string output(const std::string& name)
{
  fs::create_directories(labtest::binaryPath("tests/out"));
  const std::string path = labtest::binaryPath("tests/out/" + name);
  fs::remove(path);
  return path;
}

labtest::Image renderOn(const std::string& backend, std::vector<std::string> extra = {})
{
  const std::string png = output("backend-" + backend + ".png");
  std::vector<std::string> arguments{ model, "--output", png, "--backend", backend };
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  std::map<std::string, std::optional<std::string>> environment;
  if (backend != "x")
  {
    environment["DISPLAY"] = std::nullopt;
  }
  labtest::Run run = runLablight(arguments, environment);
  EXPECT_EQ(run.exitCode, 0) << backend << ": " << run.err;
  EXPECT_TRUE(fs::exists(png)) << backend;
  return fs::exists(png) ? labtest::readPng(png) : labtest::Image{};
}
}

TEST(Backends, AllThreeAgreeOnTheDefaultImage)
{
  const labtest::Image egl = renderOn("egl");
  const labtest::Image osmesa = renderOn("osmesa");
  const labtest::Image x = renderOn("x");
  for (const labtest::Image* image : { &egl, &osmesa, &x })
  {
    ASSERT_EQ(image->width, 1280);
    ASSERT_EQ(image->height, 720);
    EXPECT_GT(labtest::luminanceDeviation(*image), 10.0) << "blank image";
  }
  // All three rasterise with the same llvmpipe: they were measured identical, and 2/255
  // leaves room only for a rounding difference in a final copy.
  EXPECT_LE(labtest::maxChannelDifference(egl, osmesa), 2);
  EXPECT_LE(labtest::maxChannelDifference(egl, x), 2);
}

TEST(Backends, AutoWithoutDisplayRendersHeadless)
{
  const std::string png = output("auto.png");
  labtest::Run run =
    runLablight({ model, "--output", png, "--resolution", "320,200" }, { { "DISPLAY", std::nullopt } });
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const labtest::Image image = labtest::readPng(png);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
  EXPECT_EQ(labtest::maxChannelDifference(image, renderOn("egl", { "--resolution", "320,200" })), 0);
}

TEST(Backends, WithoutEGLAutoFallsBackToOSMesa)
{
  // glvnd finds no EGL vendor library: as on a machine without Mesa's EGL.
  const std::map<std::string, std::optional<std::string>> noEGL{ { "DISPLAY", std::nullopt },
    { "__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json" } };
  labtest::Run egl = runLablight({ model, "--output", output("no-egl.png"), "--backend", "egl" }, noEGL);
  EXPECT_EQ(egl.exitCode, 3);
  EXPECT_EQ(egl.err, "lablight: egl: no EGL display could be opened (neither the surfaceless platform nor a device)\n");
  const std::string png = output("fallback.png");
  labtest::Run fallback = runLablight({ model, "--output", png, "--verbose", "--resolution", "320,200" }, noEGL);
  EXPECT_EQ(fallback.exitCode, 0) << fallback.err;
  EXPECT_EQ(fallback.err, "lablight: rendered on osmesa\n");
  EXPECT_EQ(labtest::maxChannelDifference(labtest::readPng(png), renderOn("egl", { "--resolution", "320,200" })), 0);
}

TEST(Backends, UnknownBackendIsABadOption)
{
  labtest::Run run = runLablight({ model, "--output", output("no.png"), "--backend", "vulkan" });
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("unknown backend 'vulkan'"), std::string::npos) << run.err;
}

TEST(Backends, XWithoutDisplayFailsCleanly)
{
  const std::string png = output("no-x.png");
  labtest::Run unset = runLablight({ model, "--output", png, "--backend", "x" }, { { "DISPLAY", std::nullopt } });
  EXPECT_EQ(unset.exitCode, 3);
  EXPECT_EQ(unset.err, "lablight: x: DISPLAY is not set\n");
  labtest::Run unreachable = runLablight({ model, "--output", png, "--backend", "x" }, { { "DISPLAY", ":987" } });
  EXPECT_EQ(unreachable.exitCode, 3);
  EXPECT_EQ(unreachable.err, "lablight: x: cannot open display ':987'\n");
  EXPECT_FALSE(fs::exists(png));
}

TEST(Backends, WindowWithoutDisplayIsRefused)
{
  labtest::Run run = runLablight({ model }, { { "DISPLAY", std::nullopt } });
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("no display"), std::string::npos) << run.err;
}

TEST(Options, MissingModel)
{
  const std::string png = output("missing.png");
  labtest::Run run = runLablight({ "no/such/model.obj", "--output", png });
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_EQ(run.err, "lablight: no/such/model.obj: no such file\n");
  EXPECT_FALSE(fs::exists(png));
}

TEST(Options, UnwritableOutput)
{
  labtest::Run run = runLablight({ model, "--output", "/no/such/folder/out.png" });
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_EQ(run.err, "lablight: /no/such/folder/out.png: cannot be written (No such file or directory)\n");
  const std::string folder = labtest::binaryPath("tests/out");
  labtest::Run onFolder = runLablight({ model, "--output", folder });
  EXPECT_EQ(onFolder.exitCode, 1);
  EXPECT_NE(onFolder.err.find("is a directory"), std::string::npos) << onFolder.err;
}

TEST(Options, BadResolution)
{
  for (const char* bad : { "0,720", "1280", "1280x720", "-5,5", "1280,720,3", "a,b", "99999,10" })
  {
    labtest::Run run = runLablight({ model, "--output", output("bad.png"), "--resolution", bad });
    EXPECT_EQ(run.exitCode, 2) << bad;
    EXPECT_EQ(run.err.rfind("lablight: --resolution: ", 0), 0u) << bad << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "one line: " << run.err;
  }
}

TEST(Options, HelpAndVersion)
{
  labtest::Run help = runLablight({ "--help" });
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--backend"), std::string::npos);
  EXPECT_NE(help.out.find("--resolution"), std::string::npos);
  labtest::Run version = runLablight({ "--version" });
  EXPECT_EQ(version.exitCode, 0);
  EXPECT_EQ(version.out.rfind("lablight ", 0), 0u) << version.out;
}
