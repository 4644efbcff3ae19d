#include "pha/plot_canvas.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace hanim::pha {

namespace {
#include "pha/plot_font.inc"

const PlotGlyph& glyphOf(const PlotFont& f, char ch) {
  const int c = static_cast<unsigned char>(ch);
  return f.glyphs[(c >= 32 && c <= 126 ? c : '?') - 32];
}

void be32(std::string& s, uint32_t v) {
  for (int i = 3; i >= 0; --i) s += char((v >> (8 * i)) & 0xff);
}

void chunk(std::string& out, const char* type, const std::string& data) {
  be32(out, uint32_t(data.size()));
  const std::string td = std::string(type, 4) + data;
  out += td;
  be32(out, uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(td.data()), uInt(td.size()))));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}
}  // namespace

const PlotFont& plotRegularFont() { return kRegular; }
const PlotFont& plotBoldFont() { return kBold; }

int textWidth(const PlotFont& font, const std::string& text) {
  int w = 0;
  for (char ch : text) w += glyphOf(font, ch).advance;
  return w;
}

Canvas::Canvas(int w, int h) : w_(w), h_(h), px_(size_t(w) * size_t(h) * 3, 255) {}

void Canvas::set(int x, int y, uint32_t c, double a) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_ || a <= 0.0) return;
  unsigned char* p = &px_[(size_t(y) * size_t(w_) + size_t(x)) * 3];
  const unsigned char rgb[3] = {(unsigned char)(c >> 16), (unsigned char)(c >> 8), (unsigned char)c};
  for (int i = 0; i < 3; ++i) p[i] = (unsigned char)std::lround(p[i] * (1.0 - a) + rgb[i] * a);
}

void Canvas::rect(int x0, int y0, int x1, int y1, uint32_t c, double a) {
  for (int y = std::max(0, y0); y <= std::min(h_ - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(w_ - 1, x1); ++x) set(x, y, c, a);
}

void Canvas::line(double x0, double y0, double x1, double y1, uint32_t c) {
  const int n = int(std::ceil(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0)))) + 1;
  for (int i = 0; i <= n; ++i) {
    const double x = x0 + (x1 - x0) * i / n, y = y0 + (y1 - y0) * i / n;
    set(int(std::lround(x)), int(std::lround(y)), c);
    set(int(std::lround(x)), int(std::lround(y)) + 1, c, 0.5);
  }
}

PlotText Canvas::text(int x, int baseline, const std::string& s, const PlotFont& font, uint32_t c,
                      const std::string& role) {
  int pen = x;
  for (char ch : s) {
    const PlotGlyph& g = glyphOf(font, ch);
    for (int gy = 0; gy < g.height; ++gy)
      for (int gx = 0; gx < g.width; ++gx)
        if (const unsigned char v = font.bits[g.offset + size_t(gy) * size_t(g.width) + size_t(gx)])
          set(pen + g.left + gx, baseline - g.top + gy, c, v / 255.0);
    pen += g.advance;
  }
  PlotText t{s, role, x, baseline - font.ascent, pen - 1, baseline + font.descent - 1};
  texts_.push_back(t);
  return t;
}

PlotText Canvas::textUp(int baseline, int y, const std::string& s, const PlotFont& font, uint32_t c,
                        const std::string& role) {
  // glyph pixel (gx, gy) of an upright text at pen p goes to (baseline - top + gy, y - p - left - gx)
  int pen = 0;
  for (char ch : s) {
    const PlotGlyph& g = glyphOf(font, ch);
    for (int gy = 0; gy < g.height; ++gy)
      for (int gx = 0; gx < g.width; ++gx)
        if (const unsigned char v = font.bits[g.offset + size_t(gy) * size_t(g.width) + size_t(gx)])
          set(baseline - g.top + gy, y - (pen + g.left + gx), c, v / 255.0);
    pen += g.advance;
  }
  PlotText t{s, role, baseline - font.ascent, y - pen + 1, baseline + font.descent - 1, y};
  texts_.push_back(t);
  return t;
}

std::string encodePng(int width, int height, const std::vector<unsigned char>& rgb) {
  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  be32(ihdr, uint32_t(width));
  be32(ihdr, uint32_t(height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, no interlace
  chunk(out, "IHDR", ihdr);
  // Each scanline with the filter (none, sub, up, average, Paeth) whose bytes have the least sum
  // of absolute values as signed bytes, the usual heuristic (PNG specification 12.8).
  const size_t stride = size_t(width) * 3;
  std::vector<unsigned char> raw;
  raw.reserve(size_t(height) * (stride + 1));
  std::vector<unsigned char> best(stride), trial(stride);
  const std::vector<unsigned char> zero(stride, 0);
  for (int y = 0; y < height; ++y) {
    const unsigned char* row = &rgb[size_t(y) * stride];
    const unsigned char* up = y > 0 ? &rgb[size_t(y - 1) * stride] : zero.data();
    long bestCost = -1;
    int bestFilter = 0;
    for (int f = 0; f < 5; ++f) {
      long cost = 0;
      for (size_t i = 0; i < stride; ++i) {
        const int a = i >= 3 ? row[i - 3] : 0, b = up[i], c = i >= 3 ? up[i - 3] : 0;
        const int pred = f == 0 ? 0 : f == 1 ? a : f == 2 ? b : f == 3 ? (a + b) / 2 : paeth(a, b, c);
        trial[i] = (unsigned char)((row[i] - pred) & 0xff);
        cost += std::abs(int(static_cast<signed char>(trial[i])));
      }
      if (bestCost < 0 || cost < bestCost) {
        bestCost = cost;
        bestFilter = f;
        best.swap(trial);
      }
    }
    raw.push_back((unsigned char)bestFilter);
    raw.insert(raw.end(), best.begin(), best.end());
  }
  uLongf size = compressBound(uLong(raw.size()));
  std::string z(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &size, raw.data(), uLong(raw.size()), 9) != Z_OK)
    throw std::runtime_error("cannot compress the PNG image");
  z.resize(size);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

}  // namespace hanim::pha
