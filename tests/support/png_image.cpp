#include "tests/support/png_image.h"

#include <png.h>

#include <stdexcept>

namespace hanim::test {

RgbImage decodePng(const std::string& bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    throw std::runtime_error(std::string("libpng: ") + png.message);
  png.format = PNG_FORMAT_RGB;
  RgbImage img;
  img.width = int(png.width);
  img.height = int(png.height);
  img.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, img.rgb.data(), 0, nullptr))
    throw std::runtime_error(std::string("libpng: ") + png.message);
  return img;
}

std::string encodePng(const RgbImage& img) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(img.width);
  png.height = png_uint_32(img.height);
  png.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(png, size, 0, img.rgb.data(), 0, nullptr))
    throw std::runtime_error(std::string("libpng: ") + png.message);
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&png, out.data(), &size, 0, img.rgb.data(), 0, nullptr))
    throw std::runtime_error(std::string("libpng: ") + png.message);
  out.resize(size);
  return out;
}

}  // namespace hanim::test
