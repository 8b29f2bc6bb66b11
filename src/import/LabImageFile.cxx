#include "LabImageFile.h"

#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <jerror.h>
#include <jpeglib.h>
#include <png.h>
#include <stb_image.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

namespace lablight
{
namespace
{
struct FileCloser
{
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// A stream of its own over an open file, from its start (a copy of the descriptor shares
// its offset).
File streamFrom(int descriptor)
{
  const int copy = fcntl(descriptor, F_DUPFD_CLOEXEC, 0);
  if (copy < 0)
  {
    return nullptr;
  }
  lseek(copy, 0, SEEK_SET); // what cannot seek is no regular file: checkImage refuses it
  File file(fdopen(copy, "rb"));
  if (!file)
  {
    close(copy);
  }
  return file;
}

// Checks the open file, giving its size, or sets the problem.
File checkImage(File file, std::int64_t& size, DecodedImage& result)
{
  struct stat info = {};
  if (!file || fstat(fileno(file.get()), &info) != 0)
  {
    result.problem = std::string("cannot be opened (") + std::strerror(errno) + ")";
    return nullptr;
  }
  if (!S_ISREG(info.st_mode))
  {
    result.problem = "is not a regular file";
    return nullptr;
  }
  size = info.st_size;
  return file;
}

// Refuses a declared size above the limit, or above what `maxRatio` times the file's
// bytes can hold, before anything is allocated; true when it may be decoded.
bool acceptSize(DecodedImage& result, std::uint32_t width, std::uint32_t height, std::int64_t maxPixels,
  double bytesNeeded, std::int64_t fileSize, double maxRatio)
{
  result.width = static_cast<int>(std::min<std::uint32_t>(width, 0x7fffffff));
  result.height = static_cast<int>(std::min<std::uint32_t>(height, 0x7fffffff));
  const std::uint64_t pixels = std::uint64_t(width) * height;
  const std::string declared = "declares " + std::to_string(width) + "x" + std::to_string(height) + " pixels";
  if (width == 0 || height == 0 || width > 0x7fffffff || height > 0x7fffffff)
  {
    result.problem = declared + ", not an image size";
    return false;
  }
  if (pixels > static_cast<std::uint64_t>(std::max<std::int64_t>(maxPixels, 0)))
  {
    result.tooLarge = true;
    result.problem = declared + ", above the limit of " + std::to_string(maxPixels);
    return false;
  }
  if (bytesNeeded > maxRatio * double(fileSize) + 65536)
  {
    result.problem = declared + ", more than its " + std::to_string(fileSize) + " bytes can hold";
    return false;
  }
  return true;
}

// The image's pixels, `components` bytes each; null when they cannot be allocated.
vtkSmartPointer<vtkImageData> allocate(int width, int height, int components)
{
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetNumberOfComponents(components);
  if (!scalars->Allocate(vtkIdType(width) * height * components))
  {
    return nullptr;
  }
  scalars->SetNumberOfTuples(vtkIdType(width) * height);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// Row y of the file (downwards) in VTK's image (upwards).
unsigned char* fileRow(vtkImageData* image, int y, size_t rowBytes)
{
  const int height = image->GetDimensions()[1];
  return static_cast<unsigned char*>(image->GetScalarPointer()) + size_t(height - 1 - y) * rowBytes;
}

// ---- PNG: libpng longjmps out of its error handler, to the setjmp of the phase that called it.
struct PngErrors
{
  char message[256] = "";
};

[[noreturn]] void onPngError(png_structp png, png_const_charp message)
{
  auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
  std::snprintf(errors->message, sizeof errors->message, "%s", message);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp)
{
} // recoverable: libpng goes on

void readPngBytes(png_structp png, png_bytep bytes, size_t size)
{
  if (std::fread(bytes, 1, size, static_cast<std::FILE*>(png_get_io_ptr(png))) != size)
  {
    png_error(png, "the file ends early");
  }
}

struct PngReader
{
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

// Each phase holds only libpng calls, so a longjmp skips no C++ destructor.
bool readPngHeader(png_structp png, png_infop info, std::FILE* file)
{
  if (setjmp(png_jmpbuf(png)))
  {
    return false;
  }
  png_set_read_fn(png, file, readPngBytes);
  png_read_info(png, info);
  return true;
}

bool setPngTransforms(png_structp png, png_infop info, ColourChannels channels)
{
  if (setjmp(png_jmpbuf(png)))
  {
    return false;
  }
  png_set_strip_16(png);
  png_set_packing(png);
  png_set_palette_to_rgb(png);
  png_set_expand_gray_1_2_4_to_8(png);
  const bool transparency = png_get_valid(png, info, PNG_INFO_tRNS);
  if (transparency)
  {
    png_set_tRNS_to_alpha(png);
  }
  const png_byte colour = png_get_color_type(png, info);
  if (channels == ColourChannels::OpaqueAlpha && (colour & PNG_COLOR_MASK_COLOR) &&
    !(colour & PNG_COLOR_MASK_ALPHA) && !transparency)
  {
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return true;
}

bool readPngRows(png_structp png, png_bytepp rows)
{
  if (setjmp(png_jmpbuf(png)))
  {
    return false;
  }
  png_read_image(png, rows);
  return true;
}

// ---- JPEG: the same, through libjpeg's error manager.
struct JpegErrors
{
  jpeg_error_mgr manager;
  jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
};

[[noreturn]] void onJpegError(j_common_ptr cinfo)
{
  auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
  cinfo->err->format_message(cinfo, errors->message);
  std::longjmp(errors->jump, 1);
}

// Warnings are recoverable, except the end of the file before the end of the image:
// libjpeg would pad the rest with grey.
void onJpegMessage(j_common_ptr cinfo, int level)
{
  if (level < 0 && cinfo->err->msg_code == JWRN_JPEG_EOF)
  {
    onJpegError(cinfo);
  }
}

// A progressive JPEG of thousands of tiny scans costs minutes; real ones have about ten.
void onJpegProgress(j_common_ptr cinfo)
{
  constexpr int maxScans = 1000;
  if (cinfo->is_decompressor && reinterpret_cast<j_decompress_ptr>(cinfo)->input_scan_number > maxScans)
  {
    auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
    std::snprintf(errors->message, sizeof errors->message, "more than %d scans", maxScans);
    std::longjmp(errors->jump, 1);
  }
}

struct JpegReader
{
  jpeg_decompress_struct cinfo = {};
  JpegErrors errors;
  jpeg_progress_mgr progress = {};
  bool created = false;
  ~JpegReader()
  {
    if (created)
    {
      jpeg_destroy_decompress(&cinfo);
    }
  }
};

bool readJpegHeader(JpegReader& reader, std::FILE* file)
{
  if (setjmp(reader.errors.jump))
  {
    return false;
  }
  jpeg_create_decompress(&reader.cinfo);
  reader.created = true;
  reader.progress.progress_monitor = onJpegProgress;
  reader.cinfo.progress = &reader.progress;
  jpeg_stdio_src(&reader.cinfo, file);
  jpeg_read_header(&reader.cinfo, TRUE);
  return true;
}

bool startJpeg(JpegReader& reader)
{
  if (setjmp(reader.errors.jump))
  {
    return false;
  }
  jpeg_start_decompress(&reader.cinfo);
  return true;
}

bool readJpegRows(JpegReader& reader, vtkImageData* image, size_t rowBytes)
{
  if (setjmp(reader.errors.jump))
  {
    return false;
  }
  while (reader.cinfo.output_scanline < reader.cinfo.output_height)
  {
    JSAMPROW row = fileRow(image, int(reader.cinfo.output_scanline), rowBytes);
    jpeg_read_scanlines(&reader.cinfo, &row, 1);
  }
  return true;
}

DecodedImage pngFrom(std::FILE* file, std::int64_t fileSize, std::int64_t maxPixels, ColourChannels channels)
{
  DecodedImage result;
  PngErrors errors;
  PngReader reader;
  reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, onPngError, onPngWarning);
  reader.info = reader.png ? png_create_info_struct(reader.png) : nullptr;
  if (!reader.info)
  {
    result.problem = "cannot be read as a PNG (out of memory)";
    return result;
  }
  png_set_chunk_malloc_max(reader.png, 16 << 20); // text and profiles are inflated no further
  const auto failed = [&]()
  {
    result.problem = std::string("cannot be read as a PNG (") + errors.message + ")";
    result.image = nullptr;
    return result;
  };
  if (!readPngHeader(reader.png, reader.info, file))
  {
    return failed();
  }
  const std::uint32_t width = png_get_image_width(reader.png, reader.info);
  const std::uint32_t height = png_get_image_height(reader.png, reader.info);
  const double rowBytes =
    double(width) * png_get_channels(reader.png, reader.info) * png_get_bit_depth(reader.png, reader.info) / 8.0;
  // Deflate packs at most 1032 bytes into one: a file cannot hold more filtered rows than that.
  if (!acceptSize(result, width, height, maxPixels, (rowBytes + 1) * height, fileSize, 1032))
  {
    return result;
  }
  if (!setPngTransforms(reader.png, reader.info, channels))
  {
    return failed();
  }
  const int components = png_get_channels(reader.png, reader.info);
  const size_t stride = png_get_rowbytes(reader.png, reader.info);
  if (components < 1 || components > 4 || stride != size_t(width) * components)
  {
    result.problem = "cannot be read as a PNG (unexpected layout)";
    return result;
  }
  result.image = allocate(int(width), int(height), components);
  if (!result.image)
  {
    result.problem = "cannot be read as a PNG (out of memory)";
    return result;
  }
  std::vector<png_bytep> rows(height);
  for (std::uint32_t y = 0; y < height; ++y)
  {
    rows[y] = fileRow(result.image, int(y), stride);
  }
  if (!readPngRows(reader.png, rows.data()))
  {
    return failed();
  }
  return result;
}

DecodedImage jpegFrom(std::FILE* file, std::int64_t fileSize, std::int64_t maxPixels, ColourChannels channels)
{
  DecodedImage result;
  JpegReader reader;
  reader.cinfo.err = jpeg_std_error(&reader.errors.manager);
  reader.errors.manager.error_exit = onJpegError;
  reader.errors.manager.emit_message = onJpegMessage;
  const auto failed = [&]()
  {
    result.problem = std::string("cannot be read as a JPEG (") + reader.errors.message + ")";
    result.image = nullptr;
    return result;
  };
  if (!readJpegHeader(reader, file))
  {
    return failed();
  }
  jpeg_decompress_struct& cinfo = reader.cinfo;
  // Huffman coding spends at least one bit on each 8x8 block, subsampled up to 4x4: a
  // bound on what the file can hold (arithmetic coding has none).
  const double ratio = cinfo.arith_code ? 1e300 : 8.0 * 64 * 16;
  if (!acceptSize(result, cinfo.image_width, cinfo.image_height, maxPixels,
        double(cinfo.image_width) * cinfo.image_height, fileSize, ratio))
  {
    return result;
  }
  if (cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK)
  {
    result.problem = "cannot be read as a JPEG (CMYK is not supported)";
    return result;
  }
  const J_COLOR_SPACE colour = channels == ColourChannels::OpaqueAlpha ? JCS_EXT_RGBA : JCS_RGB;
  cinfo.out_color_space = cinfo.jpeg_color_space == JCS_GRAYSCALE ? JCS_GRAYSCALE : colour;
  if (!startJpeg(reader))
  {
    return failed();
  }
  const int components = cinfo.output_components;
  result.image = allocate(int(cinfo.output_width), int(cinfo.output_height), components);
  if (!result.image)
  {
    result.problem = "cannot be read as a JPEG (out of memory)";
    return result;
  }
  if (!readJpegRows(reader, result.image, size_t(cinfo.output_width) * components))
  {
    return failed();
  }
  return result;
}

// ---- BMP, TGA, PNM, HDR, GIF, PSD: stb_image, whose errors are return values.
struct StbPixels
{
  void operator()(stbi_uc* pixels) const { stbi_image_free(pixels); }
};

DecodedImage stbFrom(std::FILE* file, std::int64_t fileSize, std::int64_t maxPixels, ColourChannels)
{
  DecodedImage result;
  int width = 0;
  int height = 0;
  int components = 0;
  const auto failed = [&result]()
  {
    result.image = nullptr;
    const std::string reason = stbi_failure_reason();
    result.problem = "cannot be read as an image";
    if (reason != "unknown image type") // the file is one of stb's formats, but broken
    {
      result.problem += " (" + reason + ")";
    }
    return result;
  };
  if (!stbi_info_from_file(file, &width, &height, &components))
  {
    return failed();
  }
  // An uncompressed format at its tightest (1 bit a pixel) or RLE (128 pixels in 2 bytes).
  if (!acceptSize(result, std::uint32_t(width), std::uint32_t(height), maxPixels, double(width) * height, fileSize, 64))
  {
    return result;
  }
  std::unique_ptr<stbi_uc, StbPixels> pixels(stbi_load_from_file(file, &width, &height, &components, 0));
  if (!pixels)
  {
    return failed();
  }
  result.image = allocate(width, height, components);
  if (!result.image)
  {
    result.problem = "cannot be read as an image (out of memory)";
    return result;
  }
  const size_t rowBytes = size_t(width) * components;
  for (int y = 0; y < height; ++y)
  {
    std::memcpy(fileRow(result.image, y, rowBytes), pixels.get() + size_t(y) * rowBytes, rowBytes);
  }
  return result;
}

using Decoder =
  DecodedImage (*)(std::FILE* file, std::int64_t fileSize, std::int64_t maxPixels, ColourChannels channels);

DecodedImage decodeFile(File opened, std::int64_t maxPixels, ColourChannels channels, Decoder decoder)
{
  DecodedImage result;
  std::int64_t fileSize = 0;
  File file = checkImage(std::move(opened), fileSize, result);
  return file ? decoder(file.get(), fileSize, maxPixels, channels) : result;
}

File openPath(const std::string& path)
{
  return File(std::fopen(path.c_str(), "rb"));
}
}

ImageFormat sniffImageFormat(const std::string& path)
{
  File file = openPath(path);
  return file ? sniffImageFormat(fileno(file.get())) : ImageFormat::Unreadable;
}

ImageFormat sniffImageFormat(int descriptor)
{
  unsigned char head[8] = {};
  if (pread(descriptor, head, sizeof head, 0) <= 0)
  {
    return ImageFormat::Unreadable;
  }
  static const unsigned char png[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
  if (std::memcmp(head, png, sizeof png) == 0)
  {
    return ImageFormat::Png;
  }
  if (head[0] == 0xff && head[1] == 0xd8 && head[2] == 0xff)
  {
    return ImageFormat::Jpeg;
  }
  if (std::memcmp(head, "II*\0", 4) == 0 || std::memcmp(head, "MM\0*", 4) == 0)
  {
    return ImageFormat::Tiff;
  }
  return ImageFormat::Other;
}

DecodedImage decodePng(const std::string& path, std::int64_t maxPixels, ColourChannels channels)
{
  return decodeFile(openPath(path), maxPixels, channels, pngFrom);
}

DecodedImage decodeJpeg(const std::string& path, std::int64_t maxPixels, ColourChannels channels)
{
  return decodeFile(openPath(path), maxPixels, channels, jpegFrom);
}

DecodedImage decodeOther(const std::string& path, std::int64_t maxPixels)
{
  return decodeFile(openPath(path), maxPixels, ColourChannels::AsStored, stbFrom);
}

DecodedImage decodePng(int descriptor, std::int64_t maxPixels, ColourChannels channels)
{
  return decodeFile(streamFrom(descriptor), maxPixels, channels, pngFrom);
}

DecodedImage decodeJpeg(int descriptor, std::int64_t maxPixels, ColourChannels channels)
{
  return decodeFile(streamFrom(descriptor), maxPixels, channels, jpegFrom);
}

DecodedImage decodeOther(int descriptor, std::int64_t maxPixels)
{
  return decodeFile(streamFrom(descriptor), maxPixels, ColourChannels::AsStored, stbFrom);
}
}
