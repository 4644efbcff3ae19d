#include "pha/analyze_plot.h"

#include "core/quaternion.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace hanim::pha {

namespace {

uint32_t crc32(const unsigned char* p, size_t n, uint32_t c = 0xffffffffu) {
  static uint32_t table[256];
  static bool init = false;
  if (!init) {
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t v = i;
      for (int k = 0; k < 8; ++k) v = v & 1 ? 0xedb88320u ^ (v >> 1) : v >> 1;
      table[i] = v;
    }
    init = true;
  }
  for (size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xff] ^ (c >> 8);
  return c;
}

void be32(std::string& s, uint32_t v) {
  for (int i = 3; i >= 0; --i) s += char((v >> (8 * i)) & 0xff);
}

void chunk(std::string& out, const char* type, const std::string& data) {
  be32(out, uint32_t(data.size()));
  std::string td = std::string(type, 4) + data;
  out += td;
  be32(out, crc32(reinterpret_cast<const unsigned char*>(td.data()), td.size()) ^ 0xffffffffu);
}

struct Canvas {
  int w, h;
  std::vector<unsigned char> px;
  Canvas(int w_, int h_) : w(w_), h(h_), px(size_t(w_) * size_t(h_) * 3, 255) {}
  void set(int x, int y, uint32_t c, double a = 1.0) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    unsigned char* p = &px[(size_t(y) * size_t(w) + size_t(x)) * 3];
    const unsigned char rgb[3] = {(unsigned char)(c >> 16), (unsigned char)(c >> 8), (unsigned char)c};
    for (int i = 0; i < 3; ++i) p[i] = (unsigned char)std::lround(p[i] * (1.0 - a) + rgb[i] * a);
  }
  void rect(int x0, int y0, int x1, int y1, uint32_t c, double a = 1.0) {
    for (int y = std::max(0, y0); y <= std::min(h - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(w - 1, x1); ++x) set(x, y, c, a);
  }
  void line(double x0, double y0, double x1, double y1, uint32_t c) {  // 2-px wide, simple DDA
    const int n = int(std::ceil(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0)))) + 1;
    for (int i = 0; i <= n; ++i) {
      const double x = x0 + (x1 - x0) * i / n, y = y0 + (y1 - y0) * i / n;
      set(int(std::lround(x)), int(std::lround(y)), c);
      set(int(std::lround(x)), int(std::lround(y)) + 1, c, 0.5);
    }
  }
  // 3x5 digits and '.', scaled by 2.
  void text(int x, int y, const std::string& s, uint32_t c) {
    static const char* glyph[11] = {"111101101101111", "010110010010111", "111001111100111", "111001111001111",
                                    "101101111001001", "111100111001111", "111100111101111", "111001001001001",
                                    "111101111101111", "111101111001111", "000000000000010"};
    for (char ch : s) {
      const int g = ch == '.' ? 10 : (ch >= '0' && ch <= '9' ? ch - '0' : -1);
      if (g >= 0)
        for (int r = 0; r < 5; ++r)
          for (int k = 0; k < 3; ++k)
            if (glyph[g][r * 3 + k] == '1') rect(x + 2 * k, y + 2 * r, x + 2 * k + 1, y + 2 * r + 1, c);
      x += 8;
    }
  }
};

const uint32_t kColours[8] = {0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0xff7f0e, 0x8c564b, 0xe377c2, 0x17becf};

}  // namespace

std::string encodePng(int width, int height, const std::vector<unsigned char>& rgb) {
  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  be32(ihdr, uint32_t(width));
  be32(ihdr, uint32_t(height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, no interlace
  chunk(out, "IHDR", ihdr);
  // Raw scanlines (filter 0) in stored deflate blocks of at most 65535 bytes, zlib-wrapped.
  std::string raw;
  raw.reserve(size_t(height) * (size_t(width) * 3 + 1));
  for (int y = 0; y < height; ++y) {
    raw += '\0';
    raw.append(reinterpret_cast<const char*>(&rgb[size_t(y) * size_t(width) * 3]), size_t(width) * 3);
  }
  std::string z("\x78\x01", 2);
  for (size_t off = 0; off < raw.size() || off == 0;) {
    const size_t n = std::min<size_t>(65535, raw.size() - off);
    const bool last = off + n >= raw.size();
    z += char(last ? 1 : 0);
    z += char(n & 0xff);
    z += char(n >> 8);
    z += char(~n & 0xff);
    z += char((~n >> 8) & 0xff);
    z.append(raw, off, n);
    off += n;
    if (last) break;
  }
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  be32(z, (b << 16) | a);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

Plot plotProgram(const Timeline& tl, const Skeleton& skeleton, const BlendSettings& settings, const PlotOptions& o) {
  const int W = std::max(200, o.width), H = std::max(200, o.height);
  Blender blended(tl, skeleton, settings);
  BlendSettings off = settings;
  off.transitions = false;
  Blender hard(tl, skeleton, off);
  const double t0 = o.to > o.from ? std::max(0.0, o.from) : 0.0;
  const double t1 = o.to > o.from ? std::min(blended.duration(), o.to) : blended.duration();
  const double fps = o.fps > 0.0 ? o.fps : 120.0;
  const int n = std::max(2, int(std::ceil((t1 - t0) * fps)) + 1);
  const Pose bind = skeleton.bindLocal();
  // Angles of every bone, both blenders.
  std::vector<std::vector<double>> with(skeleton.bones.size(), std::vector<double>(size_t(n))), without = with;
  Pose p;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + (t1 - t0) * k / (n - 1);
    blended.pose(t, p);
    for (size_t b = 0; b < p.size(); ++b)
      with[b][size_t(k)] = angleBetween(bind[b].rotation, p[b].rotation) * 180.0 / 3.14159265358979;
    hard.pose(t, p);
    for (size_t b = 0; b < p.size(); ++b)
      without[b][size_t(k)] = angleBetween(bind[b].rotation, p[b].rotation) * 180.0 / 3.14159265358979;
  }
  // The joints that turn the most (sum of frame-to-frame change), ties by bone order.
  std::vector<std::pair<double, size_t>> motion;
  for (size_t b = 0; b < with.size(); ++b) {
    double m = 0.0;
    for (int k = 1; k < n; ++k) m += std::fabs(with[b][size_t(k)] - with[b][size_t(k - 1)]);
    motion.push_back({-m, b});
  }
  std::sort(motion.begin(), motion.end());
  Plot out;
  std::vector<size_t> chosen;
  for (size_t i = 0; i < motion.size() && int(i) < std::clamp(o.joints, 1, 8); ++i)
    if (motion[i].first < 0.0) chosen.push_back(motion[i].second);
  double maxDeg = 10.0;
  for (size_t b : chosen)
    for (int k = 0; k < n; ++k) maxDeg = std::max({maxDeg, with[b][size_t(k)], without[b][size_t(k)]});
  maxDeg = std::ceil(maxDeg / 10.0) * 10.0;
  Canvas c(W, H);
  const int left = 50, right = W - 10, gap = 30;
  const int panelH = (H - 3 * gap) / 2;
  for (int panel = 0; panel < 2; ++panel) {
    const int top = gap + panel * (panelH + gap), bottom = top + panelH;
    auto X = [&](double t) { return left + (right - left) * (t - t0) / std::max(1e-9, t1 - t0); };
    auto Y = [&](double d) { return bottom - (bottom - top) * d / maxDeg; };
    c.rect(left, top, right, bottom, 0xfafafa);
    if (panel == 0)  // transition windows shaded, joints marked
      for (const TransitionInfo& ti : blended.transitions()) {
        if (ti.seconds > 0.0)
          c.rect(int(X(ti.begin)), top, int(X(ti.end)), bottom, ti.lane ? 0xffd9a0 : 0x9ecae1, 0.55);
        c.rect(int(X(ti.joint)), top, int(X(ti.joint)), bottom, 0x808080, 0.6);
      }
    else
      for (const TransitionInfo& ti : hard.transitions())
        c.rect(int(X(ti.joint)), top, int(X(ti.joint)), bottom, 0x808080, 0.6);
    for (double d = 0.0; d <= maxDeg + 1e-9; d += maxDeg >= 90.0 ? 30.0 : 10.0) {  // grid and labels
      c.rect(left, int(Y(d)), right, int(Y(d)), 0xdddddd);
      char buf[16];
      std::snprintf(buf, sizeof buf, "%d", int(d));
      c.text(4, int(Y(d)) - 5, buf, 0x404040);
    }
    const double span = t1 - t0;
    const double tick = span > 40 ? 10.0 : span > 10 ? 2.0 : span > 3 ? 0.5 : 0.1;
    for (double t = std::ceil(t0 / tick) * tick; t <= t1 + 1e-9; t += tick) {
      c.rect(int(X(t)), bottom, int(X(t)), bottom + 4, 0x404040);
      char buf[16];
      std::snprintf(buf, sizeof buf, tick < 1.0 ? "%.1f" : "%.0f", t);
      c.text(int(X(t)) - 8, bottom + 7, buf, 0x404040);
    }
    c.rect(left, top, left, bottom, 0x000000);
    c.rect(left, bottom, right, bottom, 0x000000);
    const auto& data = panel == 0 ? with : without;
    for (size_t i = 0; i < chosen.size(); ++i)
      for (int k = 1; k < n; ++k) {
        const double ta = t0 + (t1 - t0) * (k - 1) / (n - 1), tb = t0 + (t1 - t0) * k / (n - 1);
        c.line(X(ta), Y(data[chosen[i]][size_t(k - 1)]), X(tb), Y(data[chosen[i]][size_t(k)]), kColours[i]);
      }
    for (size_t i = 0; i < chosen.size(); ++i)
      c.rect(right - 20 - int(i) * 16, top + 6, right - 10 - int(i) * 16, top + 14, kColours[i]);
  }
  for (size_t b : chosen) {
    out.joints.push_back(skeleton.bones[b].name);
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%06x", kColours[out.colours.size()]);
    out.colours.push_back(buf);
  }
  out.png = encodePng(W, H, c.px);
  return out;
}

}  // namespace hanim::pha
