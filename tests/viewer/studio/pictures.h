// Pictures in the studio's suites: the preview's frame as an RGB image, and the pixels where two
// pictures of the viewer differ, inside the boxes a comparison looks at.
#pragma once

#include "tests/support/png_image.h"
#include "viewer/viewer.h"

#include <QImage>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace hanim::studio::test {

using hanim::test::RgbImage;

inline RgbImage rgbOf(const QImage& picture) {
  const QImage img = picture.convertToFormat(QImage::Format_RGB888);
  RgbImage out;
  out.width = img.width();
  out.height = img.height();
  out.rgb.resize(size_t(out.width) * size_t(out.height) * 3);
  for (int y = 0; y < img.height(); ++y)
    std::copy_n(img.constScanLine(y), size_t(out.width) * 3, &out.rgb[size_t(y) * size_t(out.width) * 3]);
  return out;
}

inline int channelDifference(const uint8_t* a, const uint8_t* b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a[k]) - int(b[k])));
  return d;
}

// Pixels of `box` where the two images differ by more than `tolerance` in some channel.
inline long differingPixels(const RgbImage& a, const RgbImage& b, const hanim::viewer::PixelBox& box, int tolerance) {
  long n = 0;
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x)
      if (channelDifference(a.at(x, y), b.at(x, y)) > tolerance) ++n;
  return n;
}

// Everything but the HUD panel (whose text tells paused or playing, and the last key's effect):
// the 3D view and the strip under both.
inline std::vector<hanim::viewer::PixelBox> comparedBoxes(hanim::viewer::Viewer& v) {
  const hanim::viewer::PixelBox hud = v.hudPanelBox(), view = v.viewBox();
  std::vector<hanim::viewer::PixelBox> boxes{view};
  const int* size = v.window()->GetSize();
  if (hud.y1 + 1 < size[1]) boxes.push_back({0, hud.y1 + 1, size[0] - 1, size[1] - 1});
  return boxes;
}

inline long differing(const RgbImage& a, const RgbImage& b, const std::vector<hanim::viewer::PixelBox>& boxes,
                      int tolerance) {
  long n = 0;
  for (const hanim::viewer::PixelBox& box : boxes) n += differingPixels(a, b, box, tolerance);
  return n;
}

inline long area(const std::vector<hanim::viewer::PixelBox>& boxes) {
  long n = 0;
  for (const hanim::viewer::PixelBox& b : boxes) n += long(b.x1 - b.x0 + 1) * long(b.y1 - b.y0 + 1);
  return n;
}

}  // namespace hanim::studio::test
