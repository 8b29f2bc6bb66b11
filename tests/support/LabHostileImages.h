// Image files made to break decoders, written by the tests that feed them: a valid PNG
// or JPEG, then the same with corrupted bytes, a cut, or a header that lies about its size.
#ifndef LabHostileImages_h
#define LabHostileImages_h

#include <cstdint>
#include <string>

namespace labtest
{
/// An RGB PNG of width x height pixels, every row with the filter byte `filter` (0 to 4
/// are PNG's filters; anything else is a corrupt file).
std::string pngBytes(std::uint32_t width, std::uint32_t height, std::uint8_t filter = 0);
/// A PNG whose header declares width x height but whose data is a few bytes: a texture bomb.
std::string pngBomb(std::uint32_t width, std::uint32_t height);
/// The PNG with one bit of its IHDR chunk's CRC flipped.
std::string withBadHeaderCrc(std::string png);
/// The first half of a JPEG of width x height pixels (VTK's writer, quality 95).
std::string truncatedJpeg(int width, int height);
/// A whole JPEG, as truncatedJpeg's before the cut.
std::string jpegBytes(int width, int height);

/// Writes the bytes, creating the folders on the way.
void writeBytes(const std::string& path, const std::string& bytes);
}

#endif
