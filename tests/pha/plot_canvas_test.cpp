// The plot's raster (pha/plot_canvas.h): text drawn with the committed DejaVu glyphs lands inside
// the box it records, PNG bytes decoded by libpng (an independent decoder) give back the canvas,
// and pha/plot_font.inc is what scripts/gen-plot-font.sh makes from Debian's font.
#include "pha/plot_canvas.h"

#include "tests/support/png_image.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace hanim;
using namespace hanim::pha;

namespace {

TEST(PlotCanvas, TextInkLiesInItsBoxAndWidthsAddUp) {
  const PlotFont& f = plotRegularFont();
  EXPECT_EQ(f.pixels, 13);
  // DejaVu Sans 13 px: ascender 13, descender 4 (FreeType's metrics, scripts/gen_plot_font.cpp)
  EXPECT_EQ(f.ascent, 13);
  EXPECT_EQ(f.descent, 4);
  EXPECT_EQ(textWidth(f, "ab"), textWidth(f, "a") + textWidth(f, "b"));
  EXPECT_EQ(textWidth(f, "\x01"), textWidth(f, "?"));  // outside 32..126: drawn as '?'
  Canvas c(120, 40);
  const PlotText t = c.text(10, 25, "Hip (deg)", f, 0x000000, "axis");
  EXPECT_EQ(t.x0, 10);
  EXPECT_EQ(t.x1, 10 + textWidth(f, "Hip (deg)") - 1);
  EXPECT_EQ(t.y0, 25 - 13);
  EXPECT_EQ(t.y1, 25 + 4 - 1);
  int ink = 0, outside = 0;
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) {
      const unsigned char* p = &c.pixels()[(size_t(y) * 120 + size_t(x)) * 3];
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) continue;
      const bool in = x >= t.x0 && x <= t.x1 && y >= t.y0 && y <= t.y1;
      ++(in ? ink : outside);
    }
  EXPECT_GT(ink, 60);  // nine glyphs of ink
  EXPECT_EQ(outside, 0);
  ASSERT_EQ(c.texts().size(), 1u);
  EXPECT_EQ(c.texts()[0].role, "axis");
  // turned a quarter turn: the box is the upright one's, transposed
  const PlotText u = c.textUp(30, 35, "ab", f, 0, "axis");
  EXPECT_EQ(u.x1 - u.x0, 13 + 4 - 1);
  EXPECT_EQ(u.y1 - u.y0 + 1, textWidth(f, "ab"));
  EXPECT_EQ(u.y1, 35);
}

TEST(PlotCanvas, PngDecodedByLibpngIsTheCanvas) {
  Canvas c(97, 31);  // odd sizes: every filter's edge cases
  c.rect(3, 4, 50, 20, 0x1f77b4);
  c.line(0, 30, 96, 0, 0xd62728);
  c.text(5, 27, "0.5 s", plotBoldFont(), 0x202020, "tick");
  const test::RgbImage img = test::decodePng(encodePng(c.width(), c.height(), c.pixels()));
  ASSERT_EQ(img.width, 97);
  ASSERT_EQ(img.height, 31);
  EXPECT_EQ(img.rgb, c.pixels());
}

TEST(PlotCanvas, TheCommittedFontIsWhatTheGeneratorMakes) {
  const std::string src = HANIM_SOURCE_DIR;
  if (!std::filesystem::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf") ||
      test::run({"pkg-config", "--exists", "freetype2"}).exitCode != 0)
    GTEST_SKIP() << "fonts-dejavu-core or libfreetype-dev missing (scripts/install-deps.sh)";
  test::TempDir dir;
  const test::RunResult r = test::run({"bash", src + "/scripts/gen-plot-font.sh", dir.file("font.inc")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(test::readText(dir.file("font.inc")) == test::readText(src + "/pha/plot_font.inc"))
      << "pha/plot_font.inc differs from what scripts/gen-plot-font.sh writes";
}

}  // namespace
