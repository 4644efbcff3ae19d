// The raster the analyser's plot is drawn on: an RGB canvas with rectangles, lines and text in
// DejaVu Sans (glyph bitmaps in plot_font.inc, made by scripts/gen_plot_font.cpp, so no font
// library is needed at run time), encoded as PNG with zlib. Every text drawn is recorded with its
// pixel box, so tests can check what is written where.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hanim::pha {

/// One glyph's 8-bit coverage bitmap in a PlotFont: `bits + offset`, width x height, placed
/// `left` pixels right of the pen and `top` pixels above the baseline; the pen then moves by
/// `advance`.
struct PlotGlyph {
  uint32_t offset;
  int width, height, left, top, advance;
};

/// Printable ASCII (32..126) of one face at one pixel size.
struct PlotFont {
  const unsigned char* bits;
  const PlotGlyph* glyphs;  ///< 95 entries, glyphs[c - 32]
  int pixels;               ///< the size it was rendered at
  int ascent, descent;      ///< pixels above and below the baseline (both >= 0)
};

/// DejaVu Sans, 13 px (labels, ticks, legend).
const PlotFont& plotRegularFont();
/// DejaVu Sans Bold, 16 px (the title).
const PlotFont& plotBoldFont();

/// Width in pixels of `text` set in `font` (the sum of advances; characters outside 32..126 are
/// drawn as '?').
int textWidth(const PlotFont& font, const std::string& text);

/// A text as drawn: its string, what it is for, and its pixel box (inclusive, top-left origin;
/// the box of the glyphs' ink and the line's ascent/descent).
struct PlotText {
  std::string text;
  std::string role;  ///< "title", "legend", "panel", "axis", "tick", "transition"
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
};

class Canvas {
 public:
  /// A white canvas of w x h pixels (both > 0).
  Canvas(int w, int h);
  int width() const { return w_; }
  int height() const { return h_; }
  /// Row-major RGB, top row first, 3 bytes per pixel.
  const std::vector<unsigned char>& pixels() const { return px_; }

  /// Blends colour `c` (0xRRGGBB) over pixel (x, y) with opacity a in [0, 1]; outside: nothing.
  void set(int x, int y, uint32_t c, double a = 1.0);
  /// Fills the inclusive rectangle (clipped to the canvas).
  void rect(int x0, int y0, int x1, int y1, uint32_t c, double a = 1.0);
  /// A line about 1.5 pixels wide.
  void line(double x0, double y0, double x1, double y1, uint32_t c);
  /// Draws `text` with its baseline at y, starting at x (left), and records it with `role`.
  /// Returns its box.
  PlotText text(int x, int baseline, const std::string& text, const PlotFont& font, uint32_t c,
                const std::string& role);
  /// The same turned a quarter turn anticlockwise (read bottom to top), its baseline at x and its
  /// start at y (the bottom end).
  PlotText textUp(int baseline, int y, const std::string& text, const PlotFont& font, uint32_t c,
                  const std::string& role);
  /// Every text drawn, in order.
  const std::vector<PlotText>& texts() const { return texts_; }

 private:
  int w_, h_;
  std::vector<unsigned char> px_;
  std::vector<PlotText> texts_;
};

/// PNG encoding of an RGB image (row-major, top row first, 3 bytes per pixel: `rgb` holds
/// width * height * 3 bytes, width and height > 0): 8-bit RGB, each row with the PNG filter
/// that suits it best (least sum of absolute differences), deflated by zlib at level 9.
std::string encodePng(int width, int height, const std::vector<unsigned char>& rgb);

}  // namespace hanim::pha
