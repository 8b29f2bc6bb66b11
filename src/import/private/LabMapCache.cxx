#include "LabMapCache.h"

#include "LabOpenBeneath.h"

#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTexture.h>
#include <vtkTransform.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

namespace lablight::obj
{
namespace
{
namespace fs = std::filesystem;

// TIFF, which stb_image does not read, is read by VTK's reader (libtiff's errors return).
// Other formats VTK's factory knows (MetaImage, DICOM, ...) are no texture formats, and
// some name further files that could lie outside the texture root.
bool isMapReader(vtkImageReader2* reader)
{
  return reader->IsA("vtkTIFFReader");
}

// A VTK reader's errors, kept from the output window: the map's warning says it once.
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void*) override { this->Caught = true; }
  bool Caught = false;
};

DecodedImage readWithVtk(const std::string& file, std::int64_t maxPixels)
{
  DecodedImage result;
  result.problem = "cannot be read as an image";
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(file.c_str()));
  if (!reader || !isMapReader(reader))
  {
    return result;
  }
  vtkNew<ErrorCatcher> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(file.c_str());
  reader->UpdateInformation();
  int extent[6];
  reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  const std::int64_t width = std::int64_t(extent[1]) - extent[0] + 1;
  const std::int64_t height = std::int64_t(extent[3]) - extent[2] + 1;
  const std::int64_t depth = std::int64_t(extent[5]) - extent[4] + 1;
  if (errors->Caught || width < 1 || height < 1 || depth != 1)
  {
    return result;
  }
  if (width * height > maxPixels) // before the reader allocates them
  {
    result.tooLarge = true;
    result.problem = "declares " + std::to_string(width) + "x" + std::to_string(height) +
      " pixels, above the limit of " + std::to_string(maxPixels);
    return result;
  }
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (errors->Caught || reader->GetErrorCode() != 0 || image->GetNumberOfPoints() == 0)
  {
    return result;
  }
  result.image = image;
  result.problem.clear();
  return result;
}

// The image of the open file, read from its descriptor: VTK's TIFF reader, which takes a
// name, through the descriptor's own (/proc/self/fd), not the path again.
DecodedImage readImage(int descriptor, std::int64_t maxPixels)
{
  switch (sniffImageFormat(descriptor))
  {
    case ImageFormat::Png:
      return decodePng(descriptor, maxPixels, ColourChannels::OpaqueAlpha);
    case ImageFormat::Jpeg:
      return decodeJpeg(descriptor, maxPixels, ColourChannels::OpaqueAlpha);
    case ImageFormat::Tiff:
      return readWithVtk("/proc/self/fd/" + std::to_string(descriptor), maxPixels);
    case ImageFormat::Other:
      return decodeOther(descriptor, maxPixels);
    case ImageFormat::Unreadable:
      break;
  }
  DecodedImage unreadable;
  unreadable.problem = "cannot be read as an image";
  return unreadable;
}

// `file` relative to `root`, lexically; empty where it does not start there.
fs::path below(const fs::path& file, const fs::path& root)
{
  const fs::path relative = file.lexically_relative(root);
  return relative.empty() || *relative.begin() == ".." ? fs::path() : relative;
}

bool transformed(const tinyobj::texture_option_t& options)
{
  for (int k = 0; k < 3; ++k)
  {
    if (options.scale[k] != 1 || options.origin_offset[k] != 0)
    {
      return true;
    }
  }
  return false;
}
}

MapCache::MapCache(MapRules rules)
  : Rules(std::move(rules))
{
  if (!this->Rules.root.empty())
  {
    std::error_code error;
    this->Given = fs::absolute(this->Rules.root, error).lexically_normal();
    if (this->Given.filename().empty())
    {
      this->Given = this->Given.parent_path(); // "root/": its last element is empty
    }
    this->Root = fs::weakly_canonical(this->Given, error);
    this->RootFolder = ::open(this->Root.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  }
}

MapCache::~MapCache()
{
  if (this->RootFolder >= 0)
  {
    ::close(this->RootFolder);
  }
}

int MapCache::open(const fs::path& file, std::string& why) const
{
  const auto opened = [&why](int descriptor)
  {
    if (descriptor < 0)
    {
      why = std::string("cannot be opened (") + std::strerror(errno) + ")";
    }
    return descriptor;
  };
  if (this->Rules.root.empty())
  {
    return opened(::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK));
  }
  const std::string outside = "is outside the texture root '" + this->Rules.root.string() + "'";
  std::error_code error;
  const fs::path absolute = fs::absolute(file, error);
  fs::path relative = below(absolute, this->Given);
  if (relative.empty())
  {
    relative = below(absolute, this->Root); // the root as its links resolve
  }
  if (this->RootFolder < 0 || relative.empty())
  {
    why = outside;
    return -1;
  }
  const int descriptor = openBeneath(this->RootFolder, relative);
  if (descriptor < 0 && (errno == EXDEV || errno == ELOOP))
  {
    why = outside;
    return -1;
  }
  return opened(descriptor);
}

vtkTexture* MapCache::texture(
  const std::filesystem::path& file, const tinyobj::texture_option_t& options, std::string& why)
{
  const std::string path = file.string();
  auto image = this->Images.find(path);
  if (image == this->Images.end())
  {
    Image read;
    const int descriptor = this->open(file, read.why);
    if (descriptor >= 0)
    {
      DecodedImage decoded = readImage(descriptor, this->Rules.maxPixels);
      ::close(descriptor);
      read.data = decoded.image;
      read.why = decoded.problem;
    }
    image = this->Images.emplace(path, std::move(read)).first;
  }
  if (!image->second.data)
  {
    why = image->second.why;
    return nullptr;
  }
  std::ostringstream key;
  key << path << '|' << options.clamp;
  for (int k = 0; k < 3; ++k)
  {
    key << '|' << options.scale[k] << '|' << options.origin_offset[k];
  }
  vtkSmartPointer<vtkTexture>& texture = this->Textures[key.str()];
  if (!texture)
  {
    texture = vtkSmartPointer<vtkTexture>::New();
    texture->SetInputData(image->second.data);
    texture->InterpolateOn();
    texture->MipmapOn();
    texture->SetRepeat(!options.clamp);
    texture->SetEdgeClamp(options.clamp);
    if (transformed(options))
    {
      // OBJ's u' = s u + o, applied by VTK's mapper to the texture coordinates.
      vtkNew<vtkTransform> transform;
      transform->Translate(options.origin_offset[0], options.origin_offset[1], options.origin_offset[2]);
      transform->Scale(options.scale[0], options.scale[1], options.scale[2]);
      texture->SetTransform(transform);
    }
  }
  return texture;
}
}
