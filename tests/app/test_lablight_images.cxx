// lablight on hostile images in and out: corrupt, truncated and bomb maps, the options
// that limit them, corrupt baselines, and an output that is never damaged (a failed or
// killed run leaves the old PNG, no temporary file, and never writes into a device).
#include "LabHostileImages.h"
#include "LabProcess.h"
#include "LabTestSupport.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
class Images : public testing::Test
{
protected:
  void SetUp() override
  {
    const auto* test = testing::UnitTest::GetInstance()->current_test_info();
    this->Folder = labtest::binaryPath(std::string("tests/out/images/") + test->name());
    fs::remove_all(this->Folder);
    fs::create_directories(this->Folder);
  }

  std::string path(const std::string& name) const { return (this->Folder / name).string(); }

  /// A one-triangle model whose material (Kd 0.8 0.2 0.2) has this diffuse map.
  std::string model(const std::string& map)
  {
    labtest::writeBytes(this->path("box.mtl"), "newmtl m\nKd 0.8 0.2 0.2\nmap_Kd " + map + "\n");
    labtest::writeBytes(this->path("box.obj"),
      "mtllib box.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n");
    return this->path("box.obj");
  }

  static labtest::Run run(std::vector<std::string> arguments)
  {
    arguments.insert(arguments.begin(), { "--resolution", "160,90", "--backend", "egl" });
    return labtest::runLablight(arguments, { { "DISPLAY", std::nullopt } });
  }

  /// The model renders, and the one thing said is this warning about its map.
  void expectWarning(const std::string& map, const std::string& why, std::vector<std::string> options = {})
  {
    const std::string png = this->path("render.png");
    fs::remove(png);
    options.insert(options.begin(), { this->model(map), "--output", png });
    const labtest::Run result = run(options);
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(result.err,
      "lablight: warning: box.obj: material 'm': map_Kd '" + map + "' " + why + "; the material keeps its colours\n");
    EXPECT_EQ(labtest::readPng(png).width, 160) << "rendered all the same";
  }

  /// Exits with `code` and this one line, and writes nothing.
  void expectRefusal(std::vector<std::string> arguments, int code, const std::string& line)
  {
    const std::string png = this->path("never.png");
    arguments.insert(arguments.end(), { "--output", png });
    const labtest::Run result = run(arguments);
    EXPECT_EQ(result.exitCode, code) << line;
    EXPECT_EQ(result.err, "lablight: " + line + "\n");
    EXPECT_FALSE(fs::exists(png)) << "nothing written";
  }

  /// The names in the folder that look like a hidden temporary: `.NAME.png...`.
  std::vector<std::string> temporaries() const
  {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(this->Folder))
    {
      const std::string name = entry.path().filename().string();
      if (name[0] == '.' && name.find(".png") != std::string::npos)
      {
        found.push_back(name);
      }
    }
    return found;
  }

  static std::string contents(const std::string& file)
  {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  fs::path Folder;
};
}

TEST_F(Images, CorruptTruncatedAndBombMapsAreOneWarningEach)
{
  const std::string good = labtest::pngBytes(32, 32);
  labtest::writeBytes(this->path("crc.png"), labtest::withBadHeaderCrc(good));
  this->expectWarning("crc.png", "cannot be read as a PNG (IHDR: CRC error)");
  labtest::writeBytes(this->path("cut.png"), good.substr(0, good.size() - 20));
  this->expectWarning("cut.png", "cannot be read as a PNG (the file ends early)");
  labtest::writeBytes(this->path("filter.png"), labtest::pngBytes(4, 4, 9));
  this->expectWarning("filter.png", "cannot be read as a PNG (bad adaptive filter value)");
  labtest::writeBytes(this->path("cut.jpg"), labtest::truncatedJpeg(64, 64));
  this->expectWarning("cut.jpg", "cannot be read as a JPEG (Premature end of JPEG file)");
  labtest::writeBytes(this->path("bomb.png"), labtest::pngBomb(60000, 60000));
  this->expectWarning("bomb.png", "declares 60000x60000 pixels, above the limit of 268435456");
}

TEST_F(Images, MaxTexturePixelsAndTextureRootLimitTheMaps)
{
  labtest::writeBytes(this->path("four.png"), labtest::pngBytes(4, 4));
  this->expectWarning("four.png", "declares 4x4 pixels, above the limit of 15", { "--max-texture-pixels", "15" });
  const labtest::Run fits =
    run({ this->model("four.png"), "--max-texture-pixels", "16", "--output", this->path("a.png") });
  EXPECT_EQ(fits.exitCode, 0);
  EXPECT_EQ(fits.err, "");
  for (const char* bad : { "0", "-5", "many", "12.5" })
  {
    this->expectRefusal({ this->model("four.png"), "--max-texture-pixels", bad }, 2,
      std::string("--max-texture-pixels: expected a positive whole number of pixels, got '") + bad + "'");
  }

  fs::create_directories(this->path("uploads"));
  labtest::writeBytes(this->path("secret.png"), labtest::pngBytes(4, 4));
  const std::string root = this->path("uploads");
  this->expectWarning(
    "uploads/../secret.png", "is outside the texture root '" + root + "'", { "--texture-root", root });
  this->expectRefusal({ this->model("four.png"), "--texture-root", this->path("none") }, 2,
    "--texture-root: '" + this->path("none") + "' is not a folder");
}

TEST_F(Images, ACorruptBaselineIsBadInputInOneLine)
{
  const std::string scene = labtest::sourcePath("data/scenes/lab-flat.json");
  const std::string good = labtest::pngBytes(160, 90);
  const std::vector<std::pair<std::string, std::string>> baselines{
    { labtest::withBadHeaderCrc(good), "cannot be read as a PNG (IHDR: CRC error)" },
    { good.substr(0, good.size() / 2), "cannot be read as a PNG (the file ends early)" },
    { labtest::pngBomb(160, 90), "cannot be read as a PNG (Not enough image data)" },
  };
  for (const auto& [bytes, why] : baselines)
  {
    const std::string baseline = this->path("baseline.png");
    labtest::writeBytes(baseline, bytes);
    const labtest::Run result = run({ scene, "--reference", baseline });
    EXPECT_EQ(result.exitCode, 1) << why;
    EXPECT_EQ(result.err, "lablight: " + baseline + ": " + why + "\n");
    EXPECT_EQ(contents(baseline), bytes) << "the baseline is left as it was";
    EXPECT_FALSE(fs::exists(this->path("baseline.render.png")));
    EXPECT_FALSE(fs::exists(this->path("baseline.diff.png")));
  }
  // A bomb as large as a real image is a size mismatch, said from its header alone.
  const std::string baseline = this->path("large.png");
  labtest::writeBytes(baseline, labtest::pngBomb(60000, 60000));
  const labtest::Run large = run({ scene, "--reference", baseline });
  EXPECT_EQ(large.exitCode, 4);
  EXPECT_EQ(large.err, "lablight: " + baseline + ": the render is 160x90, the baseline 60000x60000\n");
}

TEST_F(Images, AFailedOrKilledRunLeavesTheOldOutputAndNoTemporary)
{
  const std::string target = this->path("out.png");
  labtest::writeBytes(target, "the old picture");
  labtest::writeBytes(this->path("broken.obj"), "f 1 2 3\n");
  const labtest::Run failed = run({ this->path("broken.obj"), "--output", target });
  EXPECT_EQ(failed.exitCode, 1) << failed.err;
  EXPECT_EQ(contents(target), "the old picture");
  EXPECT_EQ(this->temporaries(), std::vector<std::string>{});

  // Killed while loading, rendering or writing: a larger image makes the later moments longer.
  const std::string program = labtest::binaryPath("bin/lablight");
  const std::string scene = labtest::sourcePath("data/scenes/lab8.json");
  for (const char* when : { "0.3", "0.9", "2.5" })
  {
    const std::string command = std::string("env -u DISPLAY timeout -s KILL ") + when + " " + program + " " + scene +
      " --backend egl --resolution 4000,4000 --output " + target + " >/dev/null 2>&1";
    const int status = std::system(command.c_str());
    EXPECT_NE(status, 0) << "killed at " << when << " s";
    EXPECT_EQ(contents(target), "the old picture") << "killed at " << when << " s";
    EXPECT_EQ(this->temporaries(), std::vector<std::string>{}) << "killed at " << when << " s";
  }

  const labtest::Run done = run({ scene, "--output", target });
  EXPECT_EQ(done.exitCode, 0) << done.err;
  EXPECT_EQ(labtest::readPng(target).width, 160) << "a complete run replaces it";
  EXPECT_EQ(this->temporaries(), std::vector<std::string>{});
  struct stat info = {};
  ASSERT_EQ(stat(target.c_str(), &info), 0);
  const mode_t mask = umask(0);
  umask(mask);
  EXPECT_EQ(info.st_mode & 0777, 0666 & ~mask) << "a file's usual mode";
}

TEST_F(Images, AnOutputThatIsNoRegularFileIsRefused)
{
  const std::string scene = labtest::sourcePath("data/scenes/lab-flat.json");
  // A FIFO stands for /dev/full, which root would otherwise have replaced with the PNG.
  const std::string fifo = this->path("fifo.png");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0666), 0);
  const labtest::Run onFifo = run({ scene, "--output", fifo });
  EXPECT_EQ(onFifo.exitCode, 1);
  EXPECT_EQ(onFifo.err, "lablight: " + fifo + ": exists and is not a regular file\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  fs::create_symlink(fifo, this->path("link.png"));
  const labtest::Run onLink = run({ scene, "--output", this->path("link.png") });
  EXPECT_EQ(onLink.exitCode, 1);
  EXPECT_EQ(onLink.err, "lablight: " + this->path("link.png") + ": exists and is not a regular file\n");
  const labtest::Run onFolder = run({ scene, "--output", this->Folder.string() + "/" + "." });
  EXPECT_EQ(onFolder.exitCode, 1);
  if (geteuid() == 0)
  {
    const labtest::Run onDevice = run({ scene, "--output", "/dev/full" });
    EXPECT_EQ(onDevice.exitCode, 1);
    EXPECT_EQ(onDevice.err, "lablight: /dev/full: exists and is not a regular file\n");
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
  }
  EXPECT_EQ(this->temporaries(), std::vector<std::string>{});
}

TEST_F(Images, AResolutionAboveTheBudgetIsRefusedBeforeRendering)
{
  const std::string scene = labtest::sourcePath("data/scenes/lab-flat.json");
  this->expectRefusal({ scene, "--resolution", "16384,16384" }, 2,
    "--resolution: 16384x16384 is 268435456 pixels, above the budget of 67108864 (8192x8192)");
  this->expectRefusal({ scene, "--resolution", "16384,4097" }, 2,
    "--resolution: 16384x4097 is 67125248 pixels, above the budget of 67108864 (8192x8192)");
  const labtest::Run help = labtest::runLablight({ "--help" });
  EXPECT_NE(help.out.find("--max-texture-pixels"), std::string::npos);
  EXPECT_NE(help.out.find("--texture-root"), std::string::npos);
}
