// The lablight program as a user meets it: the demo scene, options and their mistakes,
// scene-file mistakes, and --reference. Headless (EGL, DISPLAY unset).
#include "LabProcess.h"
#include "LabTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
const std::string scenes = labtest::sourcePath("data/scenes/");

std::string out(const std::string& name)
{
  fs::create_directories(labtest::binaryPath("tests/out/app"));
  const std::string path = labtest::binaryPath("tests/out/app/" + name);
  fs::remove_all(path);
  return path;
}

// lablight with these arguments, small and headless.
labtest::Run runHeadless(std::vector<std::string> arguments)
{
  arguments.insert(arguments.begin(), { "--resolution", "320,180", "--backend", "egl" }); // later ones win
  return labtest::runLablight(arguments, { { "DISPLAY", std::nullopt } });
}

labtest::Image render(const std::string& name, std::vector<std::string> arguments)
{
  const std::string png = out(name);
  arguments.insert(arguments.end(), { "--output", png });
  const labtest::Run run = runHeadless(arguments);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(run.err, "");
  return fs::exists(png) ? labtest::readPng(png) : labtest::Image{};
}

// The one line a bad invocation prints, and its exit code.
void expectFailure(std::vector<std::string> arguments, int code, const std::string& line)
{
  arguments.insert(arguments.end(), { "--output", out("never.png") });
  const labtest::Run run = runHeadless(arguments);
  EXPECT_EQ(run.exitCode, code) << line;
  EXPECT_EQ(run.err, "lablight: " + line + "\n");
  EXPECT_FALSE(fs::exists(out("never.png"))) << "nothing half-written";
}
}

TEST(App, NoFileRendersTheLabDemoScene)
{
  const labtest::Image demo = render("demo.png", {});
  const labtest::Image lab8 = render("lab8.png", { scenes + "lab8.json" });
  ASSERT_EQ(demo.width, 320);
  EXPECT_EQ(labtest::maxChannelDifference(demo, lab8), 0);
  EXPECT_GT(labtest::luminanceDeviation(demo), 10.0);
}

TEST(App, OptionsChangeTheImage)
{
  const std::string scene = scenes + "lab-specular-maps.json";
  const labtest::Image plain = render("plain.png", { scene });
  const std::vector<std::vector<std::string>> changes = {
    { "--shading", "phong" },
    { "--no-maps" },
    { "--background", "0.5,0.5,0.5" },
    { "--light", "dir:0,-1,-1:color=1,0,0" },
    { "--light", "point:0.25,1.5,2.7:range=7" },
    { "--camera-position", "3,3,3" },
    { "--camera-focal-point", "0,0,0" },
    { "--camera-view-up", "1,1,0" },
    { "--camera-view-angle", "60" },
  };
  for (const auto& change : changes)
  {
    std::vector<std::string> arguments{ scene };
    arguments.insert(arguments.end(), change.begin(), change.end());
    const labtest::Image changed = render("changed.png", arguments);
    EXPECT_GT(labtest::fractionDifferent(plain, changed, 8), 0.01) << change[0] << " changed nothing";
  }
  // The red directional light of --light replaced the scene's white point light.
  const labtest::Image red =
    render("red.png", { scene, "--light", "dir:0,-1,-1:color=1,0,0", "--background", "0,0,0" });
  double green = 0;
  double redSum = 0;
  for (size_t i = 0; i < red.rgb.size(); i += 3)
  {
    redSum += red.rgb[i];
    green += red.rgb[i + 1];
  }
  EXPECT_GT(redSum, 10 * (green + 1)) << "a white light is still there";
}

TEST(App, AViewUpAlongTheLineOfSightStillShowsTheScene)
{
  // The scene's focal point (0, 0.55, 0) with the options' position and up: neither alone
  // is wrong, so the camera takes the nearest axis across the line of sight.
  const labtest::Image top =
    render("top.png", { scenes + "lab-flat.json", "--camera-position", "0,10,0", "--camera-view-up", "0,1,0" });
  EXPECT_GT(labtest::luminanceDeviation(top), 10.0) << "a camera with no up draws nothing";
}

TEST(App, BadOptionsAreOneLineAndExitTwo)
{
  expectFailure({ "--shading", "gouraud" }, 2, "--shading: unknown model 'gouraud' (expected blinn-phong or phong)");
  expectFailure({ "--background", "2,0,0" }, 2, "--background: each component must be between 0 and 1, got '2,0,0'");
  expectFailure({ "--background", "red" }, 2, "--background: expected three numbers X,Y,Z, got 'red'");
  expectFailure(
    { "--light", "point:1,2" }, 2, "--light 'point:1,2': position: expected three numbers X,Y,Z, got '1,2'");
  expectFailure({ "--light", "spot:0,0,0" }, 2, "--light 'spot:0,0,0': a spot light needs dir=DX,DY,DZ");
  expectFailure({ "--camera-position", "1,2" }, 2, "--camera-position: expected three numbers X,Y,Z, got '1,2'");
  expectFailure({ "--camera-view-up", "0,0,0" }, 2, "--camera-view-up: a direction cannot be zero");
  expectFailure({ "--camera-position", "0,10,0", "--camera-focal-point", "0,0,0", "--camera-view-up", "0,2,0" }, 2,
    "--camera-view-up: it lies along the line of sight");
  expectFailure({ "--camera-position", "1,2,3", "--camera-focal-point", "1,2,3" }, 2,
    "--camera-focal-point: the camera cannot look at its own position");
  expectFailure({ "--camera-view-angle", "200" }, 2, "--camera-view-angle: 200 is out of range [0.001, 179]");
  expectFailure({ "--up", "z" }, 2, "--up: unknown axis 'z' (expected +x, -x, +y, -y, +z or -z)");
  // The scene file's range, not merely (0, 180).
  expectFailure({ "--camera-view-angle", "179.5" }, 2, "--camera-view-angle: 179.5 is out of range [0.001, 179]");
  expectFailure({ "--reference-threshold", "-1", "--reference", out("ref.png") }, 2,
    "--reference-threshold: expected a number of at least 0");
  expectFailure({ "--verbose", "--quiet" }, 2, "--verbose and --quiet: give one of them");
  expectFailure(
    { "--light", "point:1e308,0,0" }, 2, "--light 'point:1e308,0,0': position: 1e+308 is out of range [-1e+09, 1e+09]");
  expectFailure(
    { "--light", "dir:0,-1e10,0" }, 2, "--light 'dir:0,-1e10,0': direction: -1e+10 is out of range [-1e+09, 1e+09]");
  expectFailure({ "--camera-position", "0,1e308,0" }, 2, "--camera-position: 1e+308 is out of range [-1e+09, 1e+09]");
  expectFailure({ "--frame-budget", "0" }, 2, "--frame-budget: 0 is out of range [1, 1000]");
  expectFailure({ "--frame-budget", "fast" }, 2, "--frame-budget: expected a number, got 'fast'");
  expectFailure({ "--frobnicate" }, 2, "The following argument was not expected: --frobnicate (see --help)");
}

TEST(App, BadFilesAreOneLineAndExitOne)
{
  const std::string folder = out("scenes");
  fs::create_directories(folder);
  const std::string bad = folder + "/lab8.json";
  std::ofstream(bad) << R"({"lights": [{"type": "point", "position": [0, 1, 0]},
    {"type": "point", "position": [2, 1.5, 0], "rnage": 50}]})";
  expectFailure({ bad }, 1, bad + ": lights[1].rnage: unknown key");
  const std::string broken = folder + "/broken.json";
  std::ofstream(broken) << "{\n  \"version\": 1,\n  \"objects\": [\n}";
  expectFailure({ broken }, 1,
    broken + ": line 4, column 1: syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal");
  expectFailure({ folder + "/model.xyz" }, 1,
    folder +
      "/model.xyz: not an .obj model, a .json scene or a data file (.vtp .vtu .vts .vtr .vti .vtk .vtm .stl .ply "
      ".gltf .glb .3ds .wrl)");
  expectFailure({ folder + "/none.json" }, 1, folder + "/none.json: no such file");
  expectFailure({ folder + "/none.obj" }, 1, folder + "/none.obj: no such file");
  const std::string overflow = folder + "/overflow.json";
  std::ofstream(overflow) << "{\"objects\": [\n  {\"model\": \"crate.obj\", \"position\": [1e999, 0, 0]}]}";
  expectFailure({ overflow }, 1, overflow + ": line 2, column 43: objects[0].position[0]: 1e999 is out of range");
}

TEST(App, VTKsOwnMessagesAreOursAndOneLine)
{
  const std::string folder = out("broken-map");
  fs::create_directories(folder);
  std::ofstream(folder + "/box.obj") << "mtllib box.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nusemtl m\nf 1/1 2/1 3/1\n";
  // A TIFF's signature, then garbage: VTK's reader factory asks each reader, and the TGA
  // reader (TGA has no signature) says why it will not read it.
  std::ofstream(folder + "/box.mtl") << "newmtl m\nmap_Kd broken.tif\n";
  std::ofstream(folder + "/broken.tif") << "II*" << '\0'
                                        << "not an image at all, but long enough to be read as a header";
  const std::string warning = "lablight: warning: box.obj: material 'm': map_Kd 'broken.tif' cannot be read as an "
                              "image; the material keeps its colours\n";
  const std::string png = out("broken-map.png");
  const labtest::Run plain = runHeadless({ folder + "/box.obj", "--output", png });
  EXPECT_EQ(plain.exitCode, 0);
  EXPECT_EQ(plain.err, warning) << "VTK's reader said something of its own";
  const labtest::Run verbose = runHeadless({ folder + "/box.obj", "--output", png, "--verbose" });
  EXPECT_NE(verbose.err.find("lablight: VTK warning: vtkTGAReader: "), std::string::npos) << verbose.err;
  EXPECT_EQ(verbose.err.find("WARN|"), std::string::npos) << "VTK's logger is silent";
}

TEST(App, ReferenceMatchesMismatchesAndMakesNewBaselines)
{
  const std::string scene = scenes + "lab-flat.json";
  const std::string baseline = out("baseline.png");
  fs::remove(baseline);
  labtest::Run missing = runHeadless({ scene, "--reference", baseline });
  EXPECT_EQ(missing.exitCode, 4);
  EXPECT_EQ(missing.err,
    "lablight: " + baseline + ": no baseline; the render was written there: look at it, and keep it if it is right\n");
  ASSERT_TRUE(fs::exists(baseline));

  labtest::Run same = runHeadless({ scene, "--reference", baseline });
  EXPECT_EQ(same.exitCode, 0) << same.err;
  EXPECT_EQ(same.out, "reference error 0 (threshold 0.001): match\n");

  const std::string render = out("different.png");
  const std::string diff = out("different.diff.png");
  labtest::Run different =
    runHeadless({ scene, "--reference", baseline, "--output", render, "--background", "0.6,0.2,0.2" });
  EXPECT_EQ(different.exitCode, 4);
  EXPECT_NE(different.out.find("MISMATCH"), std::string::npos) << different.out;
  EXPECT_NE(different.err.find("wrote " + render + " and " + diff), std::string::npos) << different.err;
  EXPECT_TRUE(fs::exists(render));
  ASSERT_TRUE(fs::exists(diff));
  EXPECT_GT(labtest::luminanceDeviation(labtest::readPng(diff)), 1.0) << "the difference image shows the change";

  const std::string notPng = out("not-a.png");
  std::ofstream(notPng) << "this is text";
  labtest::Run unreadable = runHeadless({ scene, "--reference", notPng });
  EXPECT_EQ(unreadable.exitCode, 1);
  EXPECT_EQ(unreadable.err, "lablight: " + notPng + ": not a PNG that can be read\n");

  labtest::Run resized = runHeadless({ scene, "--reference", baseline, "--resolution", "100,100" });
  EXPECT_EQ(resized.exitCode, 4);
  EXPECT_NE(resized.err.find("the render is 100x100, the baseline 320x180"), std::string::npos) << resized.err;
}

TEST(App, ReferenceMetricsTheirDefaultThresholdsAndTheirMistakes)
{
  const std::string scene = scenes + "lab-flat.json";
  const std::string baseline = out("metric-baseline.png");
  ASSERT_EQ(runHeadless({ scene, "--output", baseline }).exitCode, 0);
  const labtest::Run ssim = runHeadless({ scene, "--reference", baseline, "--reference-metric", "ssim" });
  EXPECT_EQ(ssim.exitCode, 0) << ssim.err;
  EXPECT_EQ(ssim.out, "reference error 0 (threshold 0.12): match\n");
  const labtest::Run pixels = runHeadless({ scene, "--reference", baseline, "--reference-metric", "pixels" });
  EXPECT_EQ(pixels.out, "reference error 0 (threshold 0.15): match\n");

  // Maps off: about a fifth of the SSIM lost on this scene (docs/regression-testing.md), above the default.
  const std::string render = out("metric-no-maps.png");
  const std::string heat = out("metric-no-maps.diff.png");
  const labtest::Run noMaps =
    runHeadless({ scene, "--reference", baseline, "--reference-metric", "ssim", "--no-maps", "--output", render });
  EXPECT_EQ(noMaps.exitCode, 4);
  EXPECT_NE(noMaps.out.find("(threshold 0.12): MISMATCH"), std::string::npos) << noMaps.out;
  ASSERT_TRUE(fs::exists(heat));
  const labtest::Image map = labtest::readPng(heat);
  EXPECT_EQ(map.width, 320);
  EXPECT_GT(labtest::fractionDifferent(map, labtest::readPng(baseline), 16), 0.05) << "the heat map is no copy";
  // A pixel off by 1 counts under a tolerance of 0 only.
  const labtest::Run strict = runHeadless({ scene, "--reference", baseline, "--reference-metric", "pixels",
    "--reference-tolerance", "0", "--reference-threshold", "0", "--light", "dir:0,-1,0:color=0.99,0.99,0.99" });
  EXPECT_EQ(strict.exitCode, 4) << strict.out;

  const auto refused = [&](std::vector<std::string> options, const std::string& line)
  {
    options.insert(options.begin(), { scene, "--reference", baseline });
    const labtest::Run run = runHeadless(options);
    EXPECT_EQ(run.exitCode, 2) << line;
    EXPECT_EQ(run.err, "lablight: " + line + "\n");
  };
  refused({ "--reference-metric", "psnr" }, "--reference-metric: unknown metric 'psnr' (expected vtk, ssim or pixels)");
  refused(
    { "--reference-tolerance", "256" }, "--reference-tolerance: expected a whole number from 0 to 255, got '256'");
  refused(
    { "--reference-tolerance", "1.5" }, "--reference-tolerance: expected a whole number from 0 to 255, got '1.5'");
  refused({ "--reference-threshold", "x" }, "--reference-threshold: expected a number of at least 0");
}

TEST(App, CompareReadsAPngInsteadOfRendering)
{
  const std::string baseline = out("compare-baseline.png");
  const std::string other = out("compare-other.png");
  ASSERT_EQ(runHeadless({ scenes + "lab-flat.json", "--output", baseline }).exitCode, 0);
  ASSERT_EQ(runHeadless({ scenes + "lab-flat.json", "--output", other, "--background", "1,1,1" }).exitCode, 0);
  const labtest::Run same = labtest::runLablight({ "--compare", baseline, "--reference", baseline });
  EXPECT_EQ(same.exitCode, 0) << same.err;
  EXPECT_EQ(same.out, "reference error 0 (threshold 0.001): match\n");
  const std::string heat = out("compare-other.diff.png");
  const labtest::Run differs =
    labtest::runLablight({ "--compare", other, "--reference", baseline, "--reference-metric", "ssim" });
  EXPECT_EQ(differs.exitCode, 4);
  EXPECT_NE(differs.err.find("); wrote " + heat + "\n"), std::string::npos) << differs.err;
  EXPECT_EQ(labtest::readPng(heat).width, 320);
  const labtest::Run usage = labtest::runLablight({ "--compare", other });
  EXPECT_EQ(usage.exitCode, 2);
  EXPECT_EQ(usage.err, "lablight: --compare: give --reference BASELINE, and no FILE, --output or --batch\n");
  const labtest::Run missing = labtest::runLablight({ "--compare", out("none.png"), "--reference", baseline });
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_EQ(missing.err, "lablight: " + out("none.png") + ": no such file\n");
}

TEST(App, TheSameSceneGivesTheSamePixelsEveryTimeOnEachHeadlessBackend)
{
  // What every baseline relies on (x is compared with these in test_backends).
  const labtest::Image first = render("same-egl-0.png", { scenes + "lab8.json" });
  ASSERT_GT(labtest::luminanceDeviation(first), 10.0) << "blank image";
  for (const char* backend : { "egl", "osmesa" })
  {
    for (int i = 1; i <= 3; ++i)
    {
      const labtest::Image again = render("same.png", { scenes + "lab8.json", "--backend", backend });
      EXPECT_EQ(labtest::maxChannelDifference(first, again), 0) << backend << " render " << i;
    }
  }
}

// A pillar along z: seen from the default front and above (+y up) it lies, foreshortened;
// with --up +z or a scene's camera "up" it stands upright; --up +y is the default's picture
// to the pixel.
TEST(App, UpIsTheDefaultViewsUpAxis)
{
  const std::string pillar = out("pillar.obj");
  std::ofstream(pillar) << "v -0.1 -0.1 0\nv 0.1 -0.1 0\nv 0.1 0.1 0\nv -0.1 0.1 0\n"
                           "v -0.1 -0.1 2\nv 0.1 -0.1 2\nv 0.1 0.1 2\nv -0.1 0.1 2\n"
                           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  const std::string scene = out("pillar.json");
  std::ofstream(scene) << R"({"camera": {"up": "+z"}, "background": [0, 0, 0], "objects": [{"model": "pillar.obj"}]})";
  // The height over the width of what is not background.
  const auto tallness = [](const labtest::Image& image)
  {
    int left = image.width, right = -1, top = image.height, bottom = -1;
    for (int y = 0; y < image.height; ++y)
    {
      for (int x = 0; x < image.width; ++x)
      {
        const std::uint8_t* p = image.at(x, y);
        if (p[0] + p[1] + p[2] > 30)
        {
          left = std::min(left, x);
          right = std::max(right, x);
          top = std::min(top, y);
          bottom = std::max(bottom, y);
        }
      }
    }
    return right < left ? 0.0 : double(bottom - top + 1) / (right - left + 1);
  };
  const std::vector<std::string> black{ "--background", "0,0,0", "--quiet" };
  const auto with = [&](std::vector<std::string> arguments)
  {
    arguments.insert(arguments.end(), black.begin(), black.end());
    return render("up.png", arguments);
  };
  const labtest::Image plain = with({ pillar });
  EXPECT_EQ(labtest::maxChannelDifference(plain, with({ pillar, "--up", "+y" })), 0);
  const labtest::Image upright = with({ pillar, "--up", "+z" });
  EXPECT_GT(tallness(upright), 4) << "standing: 2 tall, 0.2 wide";
  // Lying, seen from 25 degrees up: about 2 sin 25 + 0.2 cos 25 tall, against 2 cos 25 + 0.2 sin 25.
  EXPECT_LT(tallness(plain), tallness(upright) * 0.65) << "lying: shorter than standing";
  EXPECT_GT(tallness(with({ pillar, "--up", "-z" })), 4);
  EXPECT_EQ(labtest::maxChannelDifference(upright, with({ scene })), 0) << "the scene's camera.up";
}

// A box whose faces are coloured by the side they face: the default view, from the front and
// above, shows the top (the up axis' face) above the front, for --up +y (top +y red, front +z
// green) and --up +z (top +z green, front -y blue). A level view would see no top at all.
TEST(App, TheDefaultViewShowsTheTopOfABoxAboveItsFront)
{
  const std::string box = out("faces.obj");
  std::ofstream(out("faces.mtl")) << "newmtl red\nKd 1 0 0\nKs 0 0 0\nnewmtl green\nKd 0 1 0\nKs 0 0 0\n"
                                     "newmtl blue\nKd 0 0 1\nKs 0 0 0\nnewmtl grey\nKd 0.5 0.5 0.5\nKs 0 0 0\n";
  std::ofstream(box) << "mtllib faces.mtl\nv -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
                        "v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                        "usemtl red\nf 4 8 7 3\nusemtl green\nf 5 6 7 8\nusemtl blue\nf 1 2 6 5\n"
                        "usemtl grey\nf 1 4 3 2\nf 2 3 7 6\nf 1 5 8 4\n";
  // The pixels of one pure colour (channel 0 red, 1 green, 2 blue): how many, their mean row.
  const auto face = [](const labtest::Image& image, int channel)
  {
    int count = 0;
    double rows = 0;
    for (int y = 0; y < image.height; ++y)
    {
      for (int x = 0; x < image.width; ++x)
      {
        const std::uint8_t* p = image.at(x, y);
        if (p[channel] > 60 && p[(channel + 1) % 3] * 3 < p[channel] && p[(channel + 2) % 3] * 3 < p[channel])
        {
          ++count;
          rows += y;
        }
      }
    }
    return std::pair<double, double>{ double(count) / (image.width * image.height), count ? rows / count : 0.0 };
  };
  for (const auto& [up, top, front] : { std::tuple{ "+y", 0, 1 }, std::tuple{ "+z", 1, 2 } })
  {
    const labtest::Image image = render("faces.png", { box, "--up", up, "--background", "0,0,0", "--quiet" });
    ASSERT_GT(image.width, 0);
    const auto [topShare, topRow] = face(image, top);
    const auto [frontShare, frontRow] = face(image, front);
    EXPECT_GT(topShare, 0.02) << up << ": the top is seen";
    EXPECT_GT(frontShare, 0.05) << up << ": the front is seen";
    EXPECT_LT(topRow, frontRow) << up << ": the top above the front, the up axis up";
  }
}
