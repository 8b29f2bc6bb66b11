// lablight imports with vtkLabOBJImporter: warnings on stderr unless --quiet, and one
// error line with exit code 1 when nothing can be imported.
#include "LabProcess.h"
#include "LabTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using labtest::runLablight;

namespace
{
const std::string corpus = "/usr/share/assimp/models/";

labtest::Run render(const std::string& model, std::vector<std::string> extra = {})
{
  fs::create_directories(labtest::binaryPath("tests/out"));
  std::vector<std::string> arguments{ corpus + model, "--output", labtest::binaryPath("tests/out/import.png"),
    "--resolution", "160,120", "--backend", "egl" };
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return runLablight(arguments, { { "DISPLAY", std::nullopt } });
}
}

TEST(LablightImport, SpiderImportsQuietly)
{
  labtest::Run run = render("OBJ/spider.obj");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(run.err, "");
}

TEST(LablightImport, WarningsUnlessQuiet)
{
  labtest::Run run = render("OBJ/box.obj");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(run.err, "lablight: warning: box.obj: no mtllib: default material\n");
  labtest::Run quiet = render("OBJ/box.obj", { "--quiet" });
  EXPECT_EQ(quiet.exitCode, 0);
  EXPECT_EQ(quiet.err, "");
}

TEST(LablightImport, NothingImportedIsOneLineAndExitOne)
{
  for (const auto& [model, line] : std::vector<std::pair<std::string, std::string>>{
         { "OBJ/box_UTF16BE.obj", "lablight: box_UTF16BE.obj: line 1: UTF-16 text; OBJ must be ASCII or UTF-8\n" },
         { "invalid/empty.obj", "lablight: empty.obj: the file is empty\n" } })
  {
    labtest::Run run = render(model);
    EXPECT_EQ(run.exitCode, 1) << model;
    EXPECT_EQ(run.err, line);
  }
}

TEST(LablightImport, TheDefaultRigDoesNotWashOutARealModel)
{
  labtest::Run run = render("OBJ/regr01.obj", { "--quiet" });
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const labtest::Image image = labtest::readPng(labtest::binaryPath("tests/out/import.png"));
  size_t model = 0;
  size_t white = 0;
  const std::uint8_t* background = image.at(0, 0);
  for (int y = 0; y < image.height; ++y)
  {
    for (int x = 0; x < image.width; ++x)
    {
      const std::uint8_t* p = image.at(x, y);
      if (!std::equal(p, p + 3, background))
      {
        ++model;
        white += p[0] == 255 && p[1] == 255 && p[2] == 255;
      }
    }
  }
  ASSERT_GT(model, 1000u) << "the model covers part of the image";
  EXPECT_LT(static_cast<double>(white) / model, 0.01) << "the old rig clipped 96% of its pixels to white";
}
