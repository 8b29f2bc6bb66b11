// The texture root checked and opened in one step: a folder swapped for a link that leads
// out of the root, while maps are being read, never lets a map from outside through; and
// the walk that stands in for openat2 on older kernels refuses links and `..` above the root.
#include "LabHostileImages.h"
#include "LabImportSummary.h"
#include "LabObjTestFolder.h"
#include "LabOpenBeneath.h"

#include <vtkImageData.h>
#include <vtkProperty.h>
#include <vtkTexture.h>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

namespace fs = std::filesystem;

namespace
{
class TextureRoot : public labtest::ObjTestFolder
{
protected:
  void SetUp() override
  {
    labtest::ObjTestFolder::SetUp();
    this->write("root/maps/wood.png", labtest::pngBytes(2, 2));
    this->write("outside/wood.png", labtest::pngBytes(4, 4)); // told apart by its size
    fs::create_directory_symlink(this->path("outside"), this->path("root/swap"));
    this->write("root/m.mtl", "newmtl m\nmap_Kd maps/wood.png\n");
    this->write("root/model.obj",
      "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n");
  }

  std::string path(const std::string& name) const { return (this->Folder / name).string(); }

  /// The width of the map the model got, 0 for none.
  int mapWidth() const
  {
    auto importer = vtkSmartPointer<vtkLabOBJImporter>::New();
    importer->SetFileName(this->path("root/model.obj").c_str());
    importer->SetTextureRoot(this->path("root").c_str());
    importer->Update();
    vtkTexture* map = labtest::propertyOf(importer, 0)->GetTexture("diffuseTexture");
    return map ? vtkImageData::SafeDownCast(map->GetInput())->GetDimensions()[0] : 0;
  }

  /// Swaps root/maps (a folder) and root/swap (a link to outside/) in one step.
  bool swap() const
  {
    return ::renameat2(AT_FDCWD, this->path("root/maps").c_str(), AT_FDCWD, this->path("root/swap").c_str(),
             RENAME_EXCHANGE) == 0;
  }
};

/// Reads the descriptor's whole file and closes it.
std::string readAll(int descriptor)
{
  std::string bytes;
  char buffer[256];
  for (ssize_t n; (n = ::read(descriptor, buffer, sizeof buffer)) > 0;)
  {
    bytes.append(buffer, size_t(n));
  }
  ::close(descriptor);
  return bytes;
}
}

TEST_F(TextureRoot, AFolderSwappedForALinkOutsideIsRefused)
{
  EXPECT_EQ(this->mapWidth(), 2);
  ASSERT_TRUE(this->swap()) << std::strerror(errno);
  EXPECT_EQ(this->mapWidth(), 0) << "maps/ now leads outside";
  ASSERT_TRUE(this->swap());
  EXPECT_EQ(this->mapWidth(), 2);
}

// Between a check of the resolved path and an open by the path, a swap let outside/wood.png
// through (the 4x4 map): with the two in one step, every import gets the 2x2 map or none.
TEST_F(TextureRoot, SwappingWhileMapsAreReadNeverLetsOneOutsideThrough)
{
  std::atomic<bool> stop{ false };
  std::atomic<long> swaps{ 0 };
  std::thread swapper(
    [&]()
    {
      while (!stop && this->swap())
      {
        ++swaps;
      }
    });
  int inside = 0;
  int outside = 0;
  int none = 0;
  for (int i = 0; i < 400; ++i)
  {
    const int width = this->mapWidth();
    inside += width == 2;
    outside += width == 4;
    none += width == 0;
  }
  stop = true;
  swapper.join();
  EXPECT_EQ(outside, 0) << inside << " inside, " << none << " refused";
  EXPECT_EQ(inside + none, 400);
  EXPECT_GT(swaps, 1000) << "the swaps ran all along";
}

TEST_F(TextureRoot, TheWalkRefusesEveryLinkAndClimbingAboveTheRoot)
{
  const int root = ::open(this->path("root").c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  ASSERT_GE(root, 0);
  const std::string wood = labtest::pngBytes(2, 2);
  EXPECT_EQ(readAll(lablight::obj::openBeneathByWalk(root, "maps/wood.png")), wood);
  EXPECT_EQ(readAll(lablight::obj::openBeneathByWalk(root, "./maps/../maps/wood.png")), wood);
  for (const char* escape : { "../outside/wood.png", "maps/../../outside/wood.png" })
  {
    errno = 0;
    EXPECT_EQ(lablight::obj::openBeneathByWalk(root, escape), -1) << escape;
    EXPECT_EQ(errno, EXDEV) << escape;
  }
  errno = 0;
  EXPECT_EQ(lablight::obj::openBeneathByWalk(root, "swap/wood.png"), -1);
  EXPECT_EQ(errno, ELOOP);
  EXPECT_EQ(lablight::obj::openBeneathByWalk(root, this->path("outside/wood.png")), -1);
  EXPECT_EQ(errno, EXDEV);
  fs::create_symlink("maps/wood.png", this->path("root/link.png"));
  EXPECT_EQ(lablight::obj::openBeneathByWalk(root, "link.png"), -1) << "not even a link that stays inside";
  EXPECT_EQ(errno, ELOOP);
  // openat2 itself: the link inside is followed, the one outside refused.
  EXPECT_EQ(readAll(lablight::obj::openBeneath(root, "link.png")), wood);
  EXPECT_EQ(lablight::obj::openBeneath(root, "swap/wood.png"), -1);
  EXPECT_EQ(errno, EXDEV);
  ::close(root);
}
