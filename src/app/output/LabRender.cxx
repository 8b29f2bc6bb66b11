#include "LabRender.h"

#include <vtkImageData.h>
#include <vtkPNGWriter.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace fs = std::filesystem;

namespace lablight
{
PngOutput::PngOutput(std::string path)
  : Path(std::move(path))
{
}

PngOutput::~PngOutput()
{
  if (!this->Temporary.empty())
  {
    std::remove(this->Temporary.c_str());
  }
}

std::string PngOutput::reserve()
{
  const fs::path target(this->Path);
  if (target.filename().empty())
  {
    return this->Path + ": not a file name";
  }
  std::error_code error;
  if (fs::is_directory(target, error))
  {
    return this->Path + ": is a directory";
  }
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::string name = (folder / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(name.data());
  if (fd < 0)
  {
    return this->Path + ": cannot be written (" + std::strerror(errno) + ")";
  }
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask); // mkstemp makes 0600; the PNG gets a file's usual mode
  close(fd);
  this->Temporary = name;
  return {};
}

std::string PngOutput::write(vtkImageData* image)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(this->Temporary.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    return this->Path + ": writing the PNG failed";
  }
  if (std::rename(this->Temporary.c_str(), this->Path.c_str()) != 0)
  {
    return this->Path + ": cannot be written (" + std::strerror(errno) + ")";
  }
  this->Temporary.clear();
  return {};
}
}

namespace lablight
{
std::string writePngFile(const std::string& path, vtkImageData* image)
{
  PngOutput output(path);
  std::string why = output.reserve();
  return why.empty() ? output.write(image) : why;
}
}
