// Decoding image files without crashing on hostile ones: libpng and libjpeg-turbo with
// error handlers that return (VTK's readers let libpng's longjmp kill the process), and
// stb_image for the other formats maps come in (VTK's BMP reader dies on a bad header);
// the declared size checked against a pixel limit before anything is allocated.
#ifndef LabImageFile_h
#define LabImageFile_h

#include "LabLightImportModule.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>

namespace lablight
{
enum class ImageFormat
{
  Png,
  Jpeg,
  Tiff,
  Other, // no signature of these: BMP, TGA, PNM, HDR, GIF, PSD (stb_image)
  Unreadable
};

/// The format a file's first bytes say.
LABLIGHTIMPORT_EXPORT ImageFormat sniffImageFormat(const std::string& path);

struct DecodedImage
{
  vtkSmartPointer<vtkImageData> image; // 8 bits per channel, 1 to 4 channels, row 0 at the bottom (VTK's)
  std::string problem;                 // empty when decoded, else one phrase: "IHDR: CRC error"
  int width = 0;                       // as the header declares, once it could be read
  int height = 0;
  bool tooLarge = false; // refused before decoding: above maxPixels (a header that declares more
                         // than the file can hold is a problem too, but not this)
};

/// Colour pixels as the file stores them, or RGB given an opaque alpha. Maps are decoded
/// with the alpha: llvmpipe compiles the shaders that build a texture's mipmaps for each
/// format it meets, and RGB beside RGBA maps would cost a second set (Sterngarten's JPEG and
/// PNG maps: 14 of 46 LLVM compiles). Grey stays grey.
enum class ColourChannels
{
  AsStored,
  OpaqueAlpha
};

/// Decodes a PNG (16-bit channels become 8, palettes RGB, transparency alpha).
LABLIGHTIMPORT_EXPORT DecodedImage decodePng(
  const std::string& path, std::int64_t maxPixels, ColourChannels channels = ColourChannels::AsStored);
/// Decodes a baseline or grey JPEG; a truncated one is a problem, not a grey-padded image.
LABLIGHTIMPORT_EXPORT DecodedImage decodeJpeg(
  const std::string& path, std::int64_t maxPixels, ColourChannels channels = ColourChannels::AsStored);
/// Decodes BMP, TGA, PNM, HDR (tone-mapped to 8 bits), GIF (its first frame) or PSD.
LABLIGHTIMPORT_EXPORT DecodedImage decodeOther(const std::string& path, std::int64_t maxPixels);

/// The same for a file already open, read from its start: what was checked (opened inside
/// a texture root) is what is read. The descriptor stays open; its offset may move.
LABLIGHTIMPORT_EXPORT ImageFormat sniffImageFormat(int descriptor);
LABLIGHTIMPORT_EXPORT DecodedImage decodePng(
  int descriptor, std::int64_t maxPixels, ColourChannels channels = ColourChannels::AsStored);
LABLIGHTIMPORT_EXPORT DecodedImage decodeJpeg(
  int descriptor, std::int64_t maxPixels, ColourChannels channels = ColourChannels::AsStored);
LABLIGHTIMPORT_EXPORT DecodedImage decodeOther(int descriptor, std::int64_t maxPixels);
}

#endif
