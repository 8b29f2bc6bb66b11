// Scene files and --light options: what they read, and the one line each mistake gets.
#include "LabError.h"
#include "LabHugePageMalloc.h"
#include "LabExitCode.h"
#include "LabLightOption.h"
#include "LabNumbers.h"
#include "LabScene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using lablight::LightParameters;

namespace
{
class SceneFile : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->folder = fs::temp_directory_path() / ("lablight-scene-" + std::to_string(::getpid()));
    fs::create_directories(this->folder / "models");
    std::ofstream(this->folder / "models" / "crate.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    fs::create_directories(this->folder / "scenes");
  }
  void TearDown() override { fs::remove_all(this->folder); }

  // Writes lab8.json with this text and loads it.
  lablight::Scene load(const std::string& text)
  {
    std::ofstream(this->path()) << text;
    return lablight::loadScene(this->path());
  }
  // The message a scene gets, or "" when it loads.
  std::string error(const std::string& text)
  {
    try
    {
      this->load(text);
    }
    catch (const lablight::Error& e)
    {
      EXPECT_EQ(e.code, lablight::exitcode::badInput) << text;
      return e.what();
    }
    return "";
  }
  std::string path() const { return (this->folder / "scenes" / "lab8.json").string(); }

  fs::path folder;
};

// The example of the issue that defined the format.
const char* const example = R"({
  "version": 1,
  "camera": {"position": [0, 3, 12], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "view_angle": 30},
  "background": [0.05, 0.05, 0.08],
  "shading": "blinn-phong",
  "lights": [
    {"type": "directional", "direction": [-0.2, -1.0, -0.3], "color": [1, 1, 1], "ambient": 0.2, "specular": 0.5},
    {"type": "point", "position": [2, 1.5, 0], "color": [1, 0.9, 0.8], "range": 50},
    {"type": "point", "position": [-3, 1, 2], "attenuation": [1.0, 0.09, 0.032], "follow_camera": false}
  ],
  "objects": [
    {"model": "../models/crate.obj", "position": [0, 0, 0], "rotation": [0, 45, 0], "scale": 1.0},
    {"scatter": {"model": "../models/crate.obj", "count": 40, "seed": 7, "min": [-10, 0, -10], "max": [10, 3, 10]}}
  ]
})";
}

TEST_F(SceneFile, ReadsTheDocumentedExample)
{
  const lablight::Scene scene = this->load(example);
  ASSERT_TRUE(scene.camera.position);
  EXPECT_EQ(*scene.camera.position, (lablight::Vec3{ 0, 3, 12 }));
  EXPECT_EQ(*scene.camera.viewAngle, 30);
  EXPECT_EQ(*scene.background, (lablight::Vec3{ 0.05, 0.05, 0.08 }));
  EXPECT_EQ(*scene.shading, lablight::ShadingModel::BlinnPhong);
  ASSERT_EQ(scene.lights->size(), 3u);
  const LightParameters& sun = (*scene.lights)[0];
  EXPECT_EQ(sun.type, LightParameters::Type::Directional);
  EXPECT_EQ(sun.direction, (lablight::Vec3{ -0.2, -1.0, -0.3 }));
  const LightParameters& lamp = (*scene.lights)[1];
  EXPECT_EQ(lamp.type, LightParameters::Type::Point);
  EXPECT_EQ(*lamp.range, 50);
  EXPECT_EQ(lamp.colour, (lablight::Vec3{ 1, 0.9, 0.8 }));
  EXPECT_EQ(lamp.ambient, 0.2) << "the contract's default ambient strength";
  EXPECT_EQ(lamp.specular, 0.5) << "the contract's default specular strength";
  EXPECT_EQ((*scene.lights)[2].attenuation, (lablight::Attenuation{ 1.0, 0.09, 0.032 }));
  EXPECT_FALSE((*scene.lights)[2].range);
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].model, (this->folder / "models" / "crate.obj").string());
  EXPECT_EQ(scene.objects[0].rotation, (lablight::Vec3{ 0, 45, 0 }));
  ASSERT_EQ(scene.scatters.size(), 1u);
  EXPECT_EQ(scene.scatters[0].count, 40);
  EXPECT_EQ(scene.scatters[0].seed, 7u);
  EXPECT_EQ(scene.scatters[0].max, (lablight::Vec3{ 10, 3, 10 }));
}

TEST_F(SceneFile, LeftOutPartsStayUnset)
{
  const lablight::Scene scene = this->load(R"({"objects": [{"model": "../models/crate.obj"}]})");
  EXPECT_FALSE(scene.camera.position);
  EXPECT_FALSE(scene.lights) << "no lights key: the default rig, not an empty one";
  EXPECT_EQ(scene.objects[0].scale, (lablight::Vec3{ 1, 1, 1 }));
  EXPECT_EQ(this->load(R"({"lights": []})").lights->size(), 0u);
  EXPECT_EQ(this->load(R"({"objects": [{"model": "../models/crate.obj", "scale": [1, 2, 3]}]})").objects[0].scale,
    (lablight::Vec3{ 1, 2, 3 }));
}

TEST_F(SceneFile, UpIsOneOfTheSixAxes)
{
  EXPECT_FALSE(this->load("{}").camera.upAxis) << "none given: +y, as before";
  EXPECT_EQ(this->load(R"({"camera": {"up": "+z"}})").camera.upAxis, (lablight::Vec3{ 0, 0, 1 }));
  EXPECT_EQ(this->load(R"({"camera": {"up": "-x"}})").camera.upAxis, (lablight::Vec3{ -1, 0, 0 }));
  EXPECT_EQ(lablight::parseUpAxis("+y"), (lablight::Vec3{ 0, 1, 0 }));
  EXPECT_EQ(lablight::parseUpAxis("-z"), (lablight::Vec3{ 0, 0, -1 }));
  for (const char* bad : { "", "y", "+w", "++y", "+Y", "+yy" })
  {
    EXPECT_FALSE(lablight::parseUpAxis(bad)) << bad;
  }
}

TEST_F(SceneFile, EveryMistakeNamesTheFileAndTheKeyPath)
{
  const std::string file = this->path() + ": ";
  const std::vector<std::pair<std::string, std::string>> cases = {
    { R"({"lights": [{"type": "point", "position": [0,0,0]}, {"type": "point", "position": [1,1,1], "rnage": 50}]})",
      "lights[1].rnage: unknown key" },
    { R"({"lihgts": []})", "lihgts: unknown key" },
    { R"({"lights": [{"type": "directional", "direction": [0,-1,0], "range": 5}]})", "lights[0].range: unknown key" },
    { R"({"lights": [{"type": "torch", "position": [0,0,0]}]})",
      "lights[0].type: unknown value 'torch' (expected directional, point, spot)" },
    { R"({"lights": [{"type": "spot", "position": [0,0,0]}]})", "lights[0].direction: missing key" },
    { R"({"lights": [{"type": "spot", "position": [0,0,0], "direction": [0,-1,0], "inner_cone": 30, "outer_cone": 20}]})",
      "lights[0].inner_cone: the inner cone 30 is wider than the outer 20" },
    { R"({"lights": [{"type": "spot", "position": [0,0,0], "direction": [0,-1,0], "outer_cone": 90}]})",
      "lights[0].outer_cone: 90 is out of range [0.001, 89.9]" },
    { R"({"shadow_kernel": 4})", "shadow_kernel: expected 1, 3, 5 or 7" },
    { R"({"interaction": {"frame_budget": 0}})", "interaction.frame_budget: 0 is out of range [1, 1000]" },
    { R"({"interaction": {"decimation": "no"}})", "interaction.decimation: expected true or false, got string" },
    { R"({"interaction": {"budget": 40}})", "interaction.budget: unknown key" },
    { R"({"shadow_resolution": 8})", "shadow_resolution: 8 is out of range [16, 16384]" },
    { R"({"lights": [{"position": [0,0,0]}]})", "lights[0].type: missing key" },
    { R"({"lights": [{"type": "point"}]})", "lights[0].position: missing key" },
    { R"({"lights": [{"type": "point", "position": [0,0]}]})", "lights[0].position: expected 3 numbers, got 2" },
    { R"({"lights": [{"type": "point", "position": [0,"a",0]}]})",
      "lights[0].position[1]: expected a number, got string" },
    { R"({"lights": [{"type": "point", "position": [0,0,0], "ambient": 2}]})",
      "lights[0].ambient: 2 is out of range [0, 1]" },
    { R"({"lights": [{"type": "point", "position": [0,0,0], "specular": -0.5}]})",
      "lights[0].specular: -0.5 is out of range [0, 1]" },
    { R"({"lights": [{"type": "point", "position": [0,0,0], "range": 0}]})",
      "lights[0].range: 0 is out of range [1e-06, 1e+09]" },
    { R"({"lights": [{"type": "point", "position": [0,0,0], "range": 5, "attenuation": [1,0,0]}]})",
      "lights[0].attenuation: give range or attenuation, not both" },
    { R"({"lights": [{"type": "point", "position": [0,0,0], "attenuation": [0,1,0]}]})",
      "lights[0].attenuation: Kc must be above 0 (the light would divide by zero)" },
    { R"({"lights": [{"type": "directional", "direction": [0,0,0]}]})",
      "lights[0].direction: a direction cannot be zero" },
    { R"({"lights": [{"type": "point", "position": [0,0,0], "follow_camera": 1}]})",
      "lights[0].follow_camera: expected true or false, got number" },
    { R"({"lights": {"type": "point"}})", "lights: expected an array, got object" },
    { R"({"camera": {"view_angle": 180}})", "camera.view_angle: 180 is out of range [0.001, 179]" },
    { R"({"camera": {"position": [1,2,3], "focal_point": [1,2,3]}})",
      "camera.focal_point: the camera cannot look at its own position" },
    { R"({"camera": {"fov": 30}})", "camera.fov: unknown key" },
    { R"({"camera": {"up": "z"}})", "camera.up: unknown value 'z' (expected +x, -x, +y, -y, +z, -z)" },
    { R"({"camera": {"up": [0, 0, 1]}})", "camera.up: expected a string, got array" },
    { R"({"camera": {"position": [0,10,0], "focal_point": [0,0,0], "view_up": [0,2,0]}})",
      "camera.view_up: it lies along the line of sight" },
    { R"({"background": [0, 0, 1.5]})", "background[2]: 1.5 is out of range [0, 1]" },
    { R"({"shading": "gouraud"})", "shading: unknown value 'gouraud' (expected blinn-phong, phong)" },
    { R"({"version": 2})", "version: unsupported version (this lablight reads version 1)" },
    { R"({"objects": [{"model": "../models/nope.obj"}]})", "objects[0].model: no such file '../models/nope.obj'" },
    { R"({"objects": [{"model": "../models/crate.obj", "scale": 0}]})",
      "objects[0].scale: 0 is out of range [1e-09, 1e+09]" },
    { R"({"objects": [{"model": "../models/crate.obj", "colour": 1}]})", "objects[0].colour: unknown key" },
    { R"({"objects": [{"scatter": {"model": "../models/crate.obj", "count": 3.5, "min": [0,0,0], "max": [1,1,1]}}]})",
      "objects[0].scatter.count: expected a whole number, got 3.5" },
    { R"({"objects": [{"scatter": {"model": "../models/crate.obj", "count": 3, "min": [0,0,0], "max": [1,-1,1]}}]})",
      "objects[0].scatter.max: each component must be at least min's" },
    { R"({"objects": [{"scatter": {"model": "../models/crate.obj", "count": 3, "min": [0,0,0], "max": [1,1,1]}, "position": [0,0,0]}]})",
      "objects[0].position: unknown key" },
    { R"([1, 2])", "expected an object, got array" },
  };
  for (const auto& [text, message] : cases)
  {
    EXPECT_EQ(this->error(text), file + message) << text;
  }
}

TEST_F(SceneFile, SyntaxErrorsNameTheLine)
{
  EXPECT_EQ(this->error("{\n  \"version\": 1,\n  \"lights\": [,]\n}"),
    this->path() +
      ": line 3, column 14: syntax error while parsing value - unexpected ','; "
      "expected '[', '{', or a literal");
  EXPECT_EQ(this->error(""), this->path() + ": no JSON value: the file is empty");
  EXPECT_EQ(this->error(" \n\t\n"), this->path() + ": no JSON value: the file is empty");
}

TEST_F(SceneFile, NumbersBeyondADoubleNameTheLineAndTheKeyPath)
{
  EXPECT_EQ(this->error("{\"objects\": [{\"model\": \"../models/crate.obj\", \"position\": [1e999, 0, 0]}]}"),
    this->path() + ": line 1, column 64: objects[0].position[0]: 1e999 is out of range");
  EXPECT_EQ(this->error("{\"lights\": [{}, {\"type\": \"point\", \"position\": [0, -1e400, 0]}]}"),
    this->path() + ": line 1, column 56: lights[1].position[1]: -1e400 is out of range");
  EXPECT_EQ(this->error("1e999"), this->path() + ": line 1, column 5: 1e999 is out of range");
}

TEST_F(SceneFile, MissingFile)
{
  EXPECT_THROW(lablight::loadScene((this->folder / "none.json").string()), lablight::Error);
  try
  {
    lablight::loadScene((this->folder / "none.json").string());
  }
  catch (const lablight::Error& e)
  {
    EXPECT_EQ(e.code, lablight::exitcode::badInput);
    EXPECT_EQ(std::string(e.what()), (this->folder / "none.json").string() + ": no such file");
  }
}

TEST(LightOption, ReadsBothKinds)
{
  const LightParameters sun = lablight::parseLightOption("dir:-0.2,-1,-0.3:color=1,0.5,0.25:ambient=0.1:specular=0.9");
  EXPECT_EQ(sun.type, LightParameters::Type::Directional);
  EXPECT_EQ(sun.direction, (lablight::Vec3{ -0.2, -1, -0.3 }));
  EXPECT_EQ(sun.colour, (lablight::Vec3{ 1, 0.5, 0.25 }));
  EXPECT_EQ(sun.ambient, 0.1);
  EXPECT_EQ(sun.specular, 0.9);
  const LightParameters lamp = lablight::parseLightOption("point:2,1.5,0:range=32");
  EXPECT_EQ(lamp.type, LightParameters::Type::Point);
  EXPECT_EQ(lamp.position, (lablight::Vec3{ 2, 1.5, 0 }));
  EXPECT_EQ(*lamp.range, 32);
  EXPECT_EQ(lamp.ambient, 0.2);
  const LightParameters custom = lablight::parseLightOption("point:0,0,0:att=1,0.09,0.032");
  EXPECT_FALSE(custom.range);
  EXPECT_EQ(custom.attenuation, (lablight::Attenuation{ 1, 0.09, 0.032 }));
}

TEST(LightOption, ReadsSpotLights)
{
  const LightParameters spot = lablight::parseLightOption("spot:0,4,2:dir=0,-1,-0.4:cone=15,25:range=50");
  EXPECT_EQ(spot.type, LightParameters::Type::Spot);
  EXPECT_EQ(spot.position, (lablight::Vec3{ 0, 4, 2 }));
  EXPECT_EQ(spot.direction, (lablight::Vec3{ 0, -1, -0.4 }));
  EXPECT_EQ(spot.innerCone, 15);
  EXPECT_EQ(spot.outerCone, 25);
  EXPECT_EQ(*spot.range, 50);
  const LightParameters soft = lablight::parseLightOption("spot:0,0,0:dir=0,0,-1");
  EXPECT_EQ(soft.innerCone, lablight::defaultInnerCone);
  EXPECT_EQ(soft.outerCone, lablight::defaultOuterCone);
}

TEST_F(SceneFile, ReadsTheInteractionAndTheOptionsWinOverIt)
{
  lablight::Scene scene = this->load(
    R"({"interaction": {"frame_budget": 25, "image_reduction": false, "decimation": true, "fps": true}})");
  EXPECT_EQ(scene.interaction.frameBudgetMs, 25);
  EXPECT_EQ(scene.interaction.imageReduction, false);
  EXPECT_EQ(scene.interaction.decimation, true);
  EXPECT_EQ(scene.interaction.fps, true);
  EXPECT_FALSE(this->load("{}").interaction.frameBudgetMs) << "none given: the viewer's default";
  lablight::Scene given;
  given.interaction.frameBudgetMs = 60;
  given.interaction.decimation = false;
  lablight::overlaySettings(scene, given);
  EXPECT_EQ(scene.interaction.frameBudgetMs, 60);
  EXPECT_EQ(scene.interaction.decimation, false);
  EXPECT_EQ(scene.interaction.imageReduction, false) << "not given: the scene's";
}

TEST_F(SceneFile, ReadsSpotLightsAndShadowsOfEveryLight)
{
  const lablight::Scene scene =
    this->load(R"({"lights": [{"type": "spot", "position": [1, 2, 3], "direction": [0, -1, 0], "inner_cone": 10,
    "outer_cone": 20, "attenuation": [1, 0.09, 0.032], "shadows": true},
    {"type": "directional", "direction": [0, -1, 0], "shadows": true},
    {"type": "point", "position": [0, 1, 0], "shadows": true}],
    "shadow_resolution": 1024, "shadow_kernel": 5})");
  ASSERT_TRUE(scene.lights && scene.lights->size() == 3);
  EXPECT_TRUE((*scene.lights)[2].isPoint() && (*scene.lights)[2].shadows);
  EXPECT_EQ(scene.shadowResolution, 1024);
  EXPECT_EQ(scene.shadowKernel, 5);
  const LightParameters& spot = (*scene.lights)[0];
  EXPECT_TRUE(spot.isSpot() && spot.shadows);
  EXPECT_EQ(spot.position, (lablight::Vec3{ 1, 2, 3 }));
  EXPECT_EQ(spot.innerCone, 10);
  EXPECT_EQ(spot.outerCone, 20);
  EXPECT_EQ(spot.attenuation, (lablight::Attenuation{ 1, 0.09, 0.032 }));
  EXPECT_TRUE((*scene.lights)[1].shadows);
}

TEST(LightOption, EveryMistakeGetsItsLine)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
    { "torch:0,0,0", "unknown light type 'torch' (expected dir, point or spot)" },
    { "spot:0,0,0", "a spot light needs dir=DX,DY,DZ" },
    { "spot:0,0,0:dir=0,-1,0:cone=30,20", "cone: the inner cone 30 is wider than the outer 20" },
    { "spot:0,0,0:dir=0,-1,0:cone=20", "cone: expected two numbers INNER,OUTER, got '20'" },
    { "spot:0,0,0:dir=0,0,0", "dir: a direction cannot be zero" },
    { "point:0,0,0:dir=0,-1,0", "unknown key 'dir' for a point light" },
    { "point", "expected dir:DX,DY,DZ, point:X,Y,Z or spot:X,Y,Z, then :key=value options" },
    { "point:1,2", "position: expected three numbers X,Y,Z, got '1,2'" },
    { "dir:0,0,0", "direction: a direction cannot be zero" },
    { "dir:0,-1,0:range=5", "unknown key 'range' for a directional light" },
    { "point:0,0,0:range=5:att=1,0,0", "give range or att, once" },
    { "point:0,0,0:range=-1", "range: -1 is out of range [1e-06, 1e+09]" },
    { "point:0,0,0:att=0,1,1", "att: Kc must be above 0 (the light would divide by zero)" },
    { "point:0,0,0:ambient=x", "ambient: expected a number, got 'x'" },
    { "point:0,0,0:specular=3", "specular: 3 is out of range [0, 1]" },
    { "point:0,0,0:color=1,1", "color: expected three numbers X,Y,Z, got '1,1'" },
    { "point:0,0,0:shiny", "expected key=value, got 'shiny'" },
  };
  for (const auto& [text, message] : cases)
  {
    try
    {
      lablight::parseLightOption(text);
      ADD_FAILURE() << text << " was accepted";
    }
    catch (const lablight::Error& e)
    {
      EXPECT_EQ(e.code, lablight::exitcode::badUsage) << text;
      EXPECT_EQ(std::string(e.what()), "--light '" + text + "': " + message);
    }
  }
}

TEST(Numbers, ExactlyTheCountAsked)
{
  EXPECT_EQ(*lablight::parseNumbers("1,-2.5,3e2", 3), (std::vector<double>{ 1, -2.5, 300 }));
  EXPECT_FALSE(lablight::parseNumbers("1,2", 3));
  EXPECT_FALSE(lablight::parseNumbers("1,2,3,", 3));
  EXPECT_EQ(*lablight::parseNumbers("1, 2,3", 3), (std::vector<double>{ 1, 2, 3 }))
    << "spaces before a number are fine";
  EXPECT_FALSE(lablight::parseNumbers("1,2,nan", 3));
  EXPECT_FALSE(lablight::parseNumbers("1,2,3x", 3));
}

TEST_F(SceneFile, ModelBytesCountsEachFileOnce)
{
  // The fixture's crate.obj, named by an object and a scatter.
  EXPECT_EQ(lablight::modelBytes(this->load(example)), fs::file_size(this->folder / "models" / "crate.obj"));
}

TEST(HugePages, AskedOnceWhereTheKernelAdvisesAndNoneIsGiven)
{
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
  const bool advised = mode.find("[madvise]") != std::string::npos;
  setenv("GLIBC_TUNABLES", "glibc.malloc.check=0", 1);
  EXPECT_EQ(lablight::askHugePagesForChildren(), advised);
  EXPECT_STREQ(std::getenv("GLIBC_TUNABLES"), advised ? "glibc.malloc.check=0:glibc.malloc.hugetlb=1" : "glibc.malloc.check=0");
  EXPECT_FALSE(lablight::askHugePagesForChildren()) << "asked already";
  setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=0", 1);
  EXPECT_FALSE(lablight::askHugePagesForChildren()) << "the user's own setting stays";
  EXPECT_STREQ(std::getenv("GLIBC_TUNABLES"), "glibc.malloc.hugetlb=0");
  unsetenv("GLIBC_TUNABLES");
}
