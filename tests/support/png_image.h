// PNG images for tests, read and written by libpng (independent of the project's own PNG writer):
// decoding what other programs render (view3dscene screenshots) and encoding small textures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hanim::test {

/// 8-bit RGB pixels, row by row from the top.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  ///< 3 bytes per pixel, width * height pixels
  const uint8_t* at(int x, int y) const { return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3]; }
};

/// Decodes any PNG libpng reads, as 8-bit RGB (alpha composed onto black). Throws
/// std::runtime_error for a file libpng refuses.
RgbImage decodePng(const std::string& bytes);

/// The image as a PNG file's bytes.
std::string encodePng(const RgbImage& image);

}  // namespace hanim::test
