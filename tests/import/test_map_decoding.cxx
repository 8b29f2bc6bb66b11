// Hostile maps: corrupt and truncated PNG and JPEG files, texture bombs, and paths that
// leave the texture root. Each is one warning naming the material and the map, the
// material keeps its colours, and nothing crashes (VTK's own readers died on all of them).
#include "LabHostileImages.h"
#include "LabImageFile.h"
#include "LabImportSummary.h"

#include <vtkBMPWriter.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkProperty.h>
#include <vtkTexture.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
const char* triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n";

class MapDecoding : public testing::Test
{
protected:
  void SetUp() override
  {
    const auto* test = testing::UnitTest::GetInstance()->current_test_info();
    this->Folder =
      fs::temp_directory_path() / (std::string("lablight-maps-") + test->name() + "-" + std::to_string(::getpid()));
    fs::remove_all(this->Folder);
    fs::create_directories(this->Folder);
  }
  void TearDown() override { fs::remove_all(this->Folder); }

  std::string path(const std::string& name) const { return (this->Folder / name).string(); }

  /// A model in `folder` with one material per map, `m0`, `m1`, ..., each Kd 0.5 0.25 0.125.
  std::string model(const std::vector<std::string>& maps, const std::string& folder = "")
  {
    std::string mtl;
    std::string obj = "mtllib m.mtl\n" + std::string(triangle);
    for (size_t i = 0; i < maps.size(); ++i)
    {
      const std::string name = "m" + std::to_string(i);
      mtl += "newmtl " + name + "\nKd 0.5 0.25 0.125\nmap_Kd " + maps[i] + "\n";
      obj += "usemtl " + name + "\nf 1/1 2/2 3/3\n";
    }
    const std::string where = folder.empty() ? "" : folder + "/";
    labtest::writeBytes(this->path(where + "m.mtl"), mtl);
    labtest::writeBytes(this->path(where + "model.obj"), obj);
    return this->path(where + "model.obj");
  }

  static vtkSmartPointer<vtkLabOBJImporter> import(
    const std::string& file, vtkIdType maxPixels = 0, const std::string& root = "")
  {
    auto importer = vtkSmartPointer<vtkLabOBJImporter>::New();
    importer->SetFileName(file.c_str());
    if (maxPixels > 0)
    {
      importer->SetMaxTexturePixels(maxPixels);
    }
    if (!root.empty())
    {
      importer->SetTextureRoot(root.c_str());
    }
    importer->Update();
    return importer;
  }

  static std::string refused(size_t material, const std::string& map, const std::string& why)
  {
    return "model.obj: material 'm" + std::to_string(material) + "': map_Kd '" + map + "' " + why +
      "; the material keeps its colours";
  }

  /// Whether material i got its map, and kept its colours either way.
  static bool hasMap(vtkLabOBJImporter* importer, size_t i)
  {
    vtkProperty* property = labtest::propertyOf(importer, i);
    EXPECT_EQ(property->GetDiffuseColor()[1], 0.25);
    return property->GetTexture("diffuseTexture") != nullptr;
  }

  fs::path Folder;
};
}

TEST_F(MapDecoding, CorruptPngsAreOneWarningEachAndTheMaterialKeepsItsColours)
{
  const std::string good = labtest::pngBytes(64, 64);
  labtest::writeBytes(this->path("good.png"), good);
  labtest::writeBytes(this->path("crc.png"), labtest::withBadHeaderCrc(good));
  labtest::writeBytes(this->path("cut.png"), good.substr(0, good.size() / 2));
  labtest::writeBytes(this->path("filter.png"), labtest::pngBytes(4, 4, 7));
  labtest::writeBytes(this->path("signature.png"), good.substr(0, 8));
  auto importer = import(this->model({ "good.png", "crc.png", "cut.png", "filter.png", "signature.png" }));
  ASSERT_EQ(importer->GetImportedActors().size(), 5u) << importer->GetErrorMessage();
  EXPECT_EQ(importer->GetWarnings(),
    (std::vector<std::string>{ refused(1, "crc.png", "cannot be read as a PNG (IHDR: CRC error)"),
      refused(2, "cut.png", "cannot be read as a PNG (the file ends early)"),
      refused(3, "filter.png", "cannot be read as a PNG (bad adaptive filter value)"),
      refused(4, "signature.png", "cannot be read as a PNG (the file ends early)") }));
  EXPECT_TRUE(hasMap(importer, 0));
  for (size_t i = 1; i < 5; ++i)
  {
    EXPECT_FALSE(hasMap(importer, i)) << i;
  }
  vtkImageData* image = vtkImageData::SafeDownCast(
    labtest::propertyOf(importer, 0)->GetTexture("diffuseTexture")->GetInputDataObject(0, 0));
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(image->GetDimensions()[0], 64);
  EXPECT_EQ(image->GetNumberOfScalarComponents(), 4) << "an RGB map is given an opaque alpha";
  // Row 0 of the file is the top: VTK's last row. Its green is 60 + x, its blue 40 + y.
  EXPECT_EQ(*static_cast<unsigned char*>(image->GetScalarPointer(5, 63, 0)), 200);
  EXPECT_EQ(static_cast<unsigned char*>(image->GetScalarPointer(5, 63, 0))[1], 65);
  EXPECT_EQ(static_cast<unsigned char*>(image->GetScalarPointer(5, 63, 0))[2], 40);
  EXPECT_EQ(static_cast<unsigned char*>(image->GetScalarPointer(5, 63, 0))[3], 255);
  EXPECT_EQ(lablight::decodePng(this->path("good.png"), 4096).image->GetNumberOfScalarComponents(), 3)
    << "as stored, for what is not a map";
}

TEST_F(MapDecoding, TruncatedJpegIsOneWarningAndAWholeOneLoads)
{
  labtest::writeBytes(this->path("whole.jpg"), labtest::jpegBytes(64, 48));
  labtest::writeBytes(this->path("cut.jpg"), labtest::truncatedJpeg(64, 48));
  auto importer = import(this->model({ "whole.jpg", "cut.jpg" }));
  ASSERT_EQ(importer->GetImportedActors().size(), 2u) << importer->GetErrorMessage();
  EXPECT_EQ(importer->GetWarnings(),
    (std::vector<std::string>{ refused(1, "cut.jpg", "cannot be read as a JPEG (Premature end of JPEG file)") }));
  EXPECT_TRUE(hasMap(importer, 0));
  EXPECT_FALSE(hasMap(importer, 1));
  auto* whole = vtkImageData::SafeDownCast(
    labtest::propertyOf(importer, 0)->GetTexture("diffuseTexture")->GetInputDataObject(0, 0));
  ASSERT_NE(whole, nullptr);
  ASSERT_EQ(whole->GetNumberOfScalarComponents(), 4) << "a colour JPEG map is given an opaque alpha";
  EXPECT_EQ(static_cast<unsigned char*>(whole->GetScalarPointer(3, 7, 0))[3], 255);
}

TEST_F(MapDecoding, TextureBombsAreRefusedBeforeDecoding)
{
  const std::string bomb = labtest::pngBomb(60000, 60000);
  ASSERT_LT(bomb.size(), 100u) << "a tiny file";
  labtest::writeBytes(this->path("bomb.png"), bomb);
  // Under the limit, but more than deflate can pack into the file's bytes (1032 to 1).
  labtest::writeBytes(this->path("dense.png"), labtest::pngBomb(16000, 16000));
  auto importer = import(this->model({ "bomb.png", "dense.png" }));
  ASSERT_EQ(importer->GetImportedActors().size(), 2u) << importer->GetErrorMessage();
  EXPECT_EQ(importer->GetWarnings(),
    (std::vector<std::string>{ refused(0, "bomb.png", "declares 60000x60000 pixels, above the limit of 268435456"),
      refused(1, "dense.png",
        "declares 16000x16000 pixels, more than its " + std::to_string(bomb.size()) + " bytes can hold") }));
  EXPECT_FALSE(hasMap(importer, 0));
  EXPECT_FALSE(hasMap(importer, 1));
}

TEST_F(MapDecoding, MaxTexturePixelsIsTheLargestMapRead)
{
  labtest::writeBytes(this->path("four.png"), labtest::pngBytes(4, 4));
  labtest::writeBytes(this->path("four.jpg"), labtest::jpegBytes(4, 4));
  vtkNew<vtkBMPWriter> bmp; // BMP is read by stb_image, as the other formats that are not PNG or JPEG
  vtkNew<vtkImageData> pixels;
  pixels->SetDimensions(4, 4, 1);
  pixels->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  bmp->SetInputData(pixels);
  bmp->SetFileName(this->path("four.bmp").c_str());
  bmp->Write();
  const std::string file = this->model({ "four.png", "four.jpg", "four.bmp" });
  auto fits = import(file, 16);
  EXPECT_EQ(fits->GetWarnings(), std::vector<std::string>{}) << labtest::joined(fits->GetWarnings());
  for (size_t i = 0; i < 3; ++i)
  {
    EXPECT_TRUE(hasMap(fits, i)) << i;
  }
  auto above = import(file, 15);
  const std::string why = "declares 4x4 pixels, above the limit of 15";
  EXPECT_EQ(above->GetWarnings(),
    (std::vector<std::string>{
      refused(0, "four.png", why), refused(1, "four.jpg", why), refused(2, "four.bmp", why) }));
  std::ostringstream printed;
  above->Print(printed);
  EXPECT_NE(printed.str().find("MaxTexturePixels: 15\n"), std::string::npos) << printed.str();
  EXPECT_NE(printed.str().find("TextureRoot: (none)\n"), std::string::npos) << printed.str();
  EXPECT_EQ(vtkSmartPointer<vtkLabOBJImporter>::New()->GetMaxTexturePixels(), 16384 * 16384);
}

TEST_F(MapDecoding, TextureRootRefusesMapsOutsideItAfterDotsAndLinks)
{
  labtest::writeBytes(this->path("root/in.png"), labtest::pngBytes(2, 2));
  labtest::writeBytes(this->path("outside.png"), labtest::pngBytes(2, 2));
  fs::create_symlink(this->path("outside.png"), this->path("root/link.png"));
  fs::create_directories(this->path("root/sub"));
  fs::create_symlink("../in.png", this->path("root/sub/inner.png")); // a relative link inside stays inside
  // An absolute link is refused even where it points inside (openat2's RESOLVE_BENEATH).
  fs::create_symlink(this->path("root/in.png"), this->path("root/sub/absolute.png"));
  const std::string file =
    this->model({ "in.png", "../outside.png", "link.png", "sub/../sub/inner.png", "sub/absolute.png" }, "root");
  auto anywhere = import(file);
  EXPECT_EQ(anywhere->GetWarnings(), std::vector<std::string>{}) << labtest::joined(anywhere->GetWarnings());
  const std::string root = this->path("root") + "/";
  auto confined = import(file, 0, root);
  const std::string outside = "is outside the texture root '" + root + "'";
  EXPECT_EQ(confined->GetWarnings(),
    (std::vector<std::string>{ refused(1, "../outside.png", outside), refused(2, "link.png", outside),
      refused(4, "sub/absolute.png", outside) }));
  EXPECT_TRUE(hasMap(confined, 0));
  EXPECT_FALSE(hasMap(confined, 1));
  EXPECT_FALSE(hasMap(confined, 2));
  EXPECT_TRUE(hasMap(confined, 3));
  EXPECT_FALSE(hasMap(confined, 4));
  // A root given through a link and with `..` is resolved too.
  fs::create_directory_symlink(this->path("root"), this->path("alias"));
  auto aliased = import(file, 0, this->path("alias/sub/.."));
  EXPECT_EQ(aliased->GetWarnings().size(), 3u) << labtest::joined(aliased->GetWarnings());
  EXPECT_TRUE(hasMap(aliased, 0));
  EXPECT_TRUE(hasMap(aliased, 3));
}

// Found by fuzz_texture: VTK's BMP reader dereferenced null on a header of 256x0 pixels at
// 0 bits each. Such a BMP is one warning; a whole one keeps its pixels, row 0 at the bottom.
TEST_F(MapDecoding, BadBmpHeaderIsOneWarningAndAWholeBmpKeepsItsPixels)
{
  std::string header(54, '\0');
  header[0] = 'B';
  header[1] = 'M';
  header[10] = 54; // pixels at 54
  header[14] = 40; // the header's own size
  header[19] = 1;  // width 256, height 0, 0 planes, 0 bits a pixel
  labtest::writeBytes(this->path("zero.bmp"), header + std::string(120, '\0'));
  vtkNew<vtkImageData> pixels;
  pixels->SetDimensions(2, 2, 1);
  pixels->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int y = 0; y < 2; ++y)
  {
    for (int x = 0; x < 2; ++x)
    {
      auto* rgb = static_cast<unsigned char*>(pixels->GetScalarPointer(x, y, 0));
      rgb[0] = static_cast<unsigned char>(10 + x);
      rgb[1] = static_cast<unsigned char>(20 + y);
      rgb[2] = 30;
    }
  }
  vtkNew<vtkBMPWriter> bmp;
  bmp->SetInputData(pixels);
  bmp->SetFileName(this->path("whole.bmp").c_str());
  bmp->Write();
  auto importer = import(this->model({ "whole.bmp", "zero.bmp" }));
  ASSERT_EQ(importer->GetImportedActors().size(), 2u) << importer->GetErrorMessage();
  EXPECT_EQ(importer->GetWarnings(), std::vector<std::string>{ refused(1, "zero.bmp", "cannot be read as an image") });
  EXPECT_TRUE(hasMap(importer, 0));
  EXPECT_FALSE(hasMap(importer, 1));
  vtkImageData* image = vtkImageData::SafeDownCast(
    labtest::propertyOf(importer, 0)->GetTexture("diffuseTexture")->GetInputDataObject(0, 0));
  ASSERT_NE(image, nullptr);
  const auto* corner = static_cast<unsigned char*>(image->GetScalarPointer(1, 0, 0));
  EXPECT_EQ(corner[0], 11);
  EXPECT_EQ(corner[1], 20);
  EXPECT_EQ(corner[2], 30);
  EXPECT_EQ(static_cast<unsigned char*>(image->GetScalarPointer(0, 1, 0))[1], 21);
}
