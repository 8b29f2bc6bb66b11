#include "LabHostileImages.h"

#include <vtkImageData.h>
#include <vtkJPEGWriter.h>
#include <vtkNew.h>
#include <vtkUnsignedCharArray.h>

#include <zlib.h>

#include <filesystem>
#include <fstream>

namespace labtest
{
namespace
{
void appendBigEndian(std::string& out, std::uint32_t value)
{
  for (int shift = 24; shift >= 0; shift -= 8)
  {
    out += static_cast<char>((value >> shift) & 0xff);
  }
}

void appendChunk(std::string& out, const char* type, const std::string& data)
{
  appendBigEndian(out, static_cast<std::uint32_t>(data.size()));
  const std::string typed = type + data;
  out += typed;
  appendBigEndian(out, crc32(0, reinterpret_cast<const Bytef*>(typed.data()), static_cast<uInt>(typed.size())));
}

std::string png(std::uint32_t width, std::uint32_t height, const std::string& rows)
{
  std::string header;
  appendBigEndian(header, width);
  appendBigEndian(header, height);
  header += std::string("\x08\x02\x00\x00\x00", 5); // 8 bits, RGB, deflate, no filter method, not interlaced
  uLongf size = compressBound(static_cast<uLong>(rows.size()));
  std::string data(size, '\0');
  compress(reinterpret_cast<Bytef*>(data.data()), &size, reinterpret_cast<const Bytef*>(rows.data()),
    static_cast<uLong>(rows.size()));
  data.resize(size);
  std::string out = "\x89PNG\r\n\x1a\n";
  appendChunk(out, "IHDR", header);
  appendChunk(out, "IDAT", data);
  appendChunk(out, "IEND", "");
  return out;
}
}

std::string pngBytes(std::uint32_t width, std::uint32_t height, std::uint8_t filter)
{
  std::string rows;
  for (std::uint32_t y = 0; y < height; ++y)
  {
    rows += static_cast<char>(filter);
    for (std::uint32_t x = 0; x < width; ++x)
    {
      rows += std::string{ char(200), char(60 + x % 100), char(40 + y % 100) };
    }
  }
  return png(width, height, rows);
}

std::string pngBomb(std::uint32_t width, std::uint32_t height)
{
  return png(width, height, std::string(16, '\0'));
}

std::string withBadHeaderCrc(std::string png)
{
  png[8 + 8 + 13] ^= 1; // signature, IHDR's length and type, its 13 bytes: the CRC's first byte
  return png;
}

std::string jpegBytes(int width, int height)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int i = 0; i < width * height * 3; ++i)
  {
    pixels[i] = static_cast<unsigned char>((i * 7) % 251);
  }
  vtkNew<vtkJPEGWriter> writer;
  writer->SetInputData(image);
  writer->SetQuality(95);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)), bytes->GetNumberOfValues());
}

std::string truncatedJpeg(int width, int height)
{
  const std::string whole = jpegBytes(width, height);
  return whole.substr(0, whole.size() / 2);
}

void writeBytes(const std::string& path, const std::string& bytes)
{
  const std::filesystem::path file(path);
  if (file.has_parent_path())
  {
    std::filesystem::create_directories(file.parent_path());
  }
  std::ofstream(file, std::ios::binary) << bytes;
}
}
