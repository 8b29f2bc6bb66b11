// A temporary folder per test, where it writes the OBJ, MTL and image files it imports.
#ifndef LabObjTestFolder_h
#define LabObjTestFolder_h

#include "LabImportSummary.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace labtest
{
class ObjTestFolder : public testing::Test
{
protected:
  void SetUp() override
  {
    const auto* test = testing::UnitTest::GetInstance()->current_test_info();
    this->Folder = std::filesystem::temp_directory_path() /
      (std::string("lablight-") + test->name() + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(this->Folder);
    std::filesystem::create_directories(this->Folder);
  }
  void TearDown() override { std::filesystem::remove_all(this->Folder); }

  std::string write(const std::string& name, const std::string& text)
  {
    const std::filesystem::path path = this->Folder / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }

  vtkSmartPointer<vtkLabOBJImporter> importText(const std::string& obj)
  {
    return labtest::import(this->write("model.obj", obj));
  }

  std::filesystem::path Folder;
};
}

#endif
