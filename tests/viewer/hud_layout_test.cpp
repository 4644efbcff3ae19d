// The HUD and the timeline strip on screen: the HUD panel never covers a figure (found on the
// rendered image), and inside a `parallel` (pha-spec §9) the HUD names the clip of every branch
// and the strip shows the branches on rows of their own, both as `pha timeline --json` (the
// linker's timeline, read through the CLI) says.
#include "tests/viewer/viewer_fixture.h"

#include "viewer/hud.h"

#include <nlohmann/json.hpp>

#include <set>

namespace hanim::viewer::test {
namespace {

using hanim::test::TempDir;

// Pixels where two captures differ by more than 24 in some channel.
std::vector<uint8_t> diffMask(const Image& a, const Image& b) {
  std::vector<uint8_t> m(size_t(a.width) * size_t(a.height), 0);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])) > 24) m[size_t(y) * size_t(a.width) + size_t(x)] = 1;
  return m;
}

bool inside(const PixelBox& b, int x, int y) { return x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1; }

// At 640 x 480 (the size the issue asks to be readable at), at three times of the sample walk:
// the figure's pixels (captures with and without it, overlays off) and the HUD's (text on the
// panel; outside it, what the overlays change) never meet; the HUD's text lies in its panel, the figure's
// projection lies whole in the 3D view beside it.
TEST(HudLayout, TheHudNeverCoversTheFigure) {
  requireDisplay();
  TempDir dir;
  const WalkingMira m = convertMira(dir.path());
  if (!m.skip.empty()) GTEST_SKIP() << m.skip;
  ASSERT_EQ(m.error, "");
  auto v = smallViewer({m.mesh}, 640, 480);
  playProgram(*v, m.program);
  v->frameCamera();
  const PixelBox panel = v->hudPanelBox(), view = v->viewBox();
  EXPECT_GT(panel.x1 - panel.x0 + 1, 150);  // 34 columns of a 10 px Courier: 204 px + padding
  EXPECT_EQ(view.x0, panel.x1 + 1);
  for (const double t : {0.5, 3.2, 12.0}) {
    v->clock().seek(t);
    v->setOverlaysVisible(false);
    const Image withFigure = v->capture();
    v->figure(0).setVisible(false);
    const Image bare = v->capture();
    v->setOverlaysVisible(true);
    const Image hud = v->capture();
    v->figure(0).setVisible(true);
    // the figure: what changes when it is hidden; outside the HUD panel, whatever the overlays
    // change; inside it, text: pixels far from the panel's plain background
    const std::vector<uint8_t> figure = diffMask(withFigure, bare), overlay = diffMask(hud, bare);
    const uint8_t* background = hud.at(panel.x1 - 1, panel.y1 - 1);  // the panel's bottom right: no text
    std::vector<uint8_t> text(overlay.size(), 0);
    for (int y = 0; y < hud.height; ++y)
      for (int x = 0; x < hud.width; ++x) {
        const size_t k = size_t(y) * size_t(hud.width) + size_t(x);
        if (!inside(panel, x, y)) {
          text[k] = overlay[k];
          continue;
        }
        for (int c = 0; c < 3; ++c)
          if (std::abs(int(hud.at(x, y)[c]) - int(background[c])) > 24) text[k] = 1;
      }
    size_t figurePixels = 0, textPixels = 0;
    const int stripTop = view.y1 + 1;  // the strip's rows are overlay too; the HUD is above them
    for (int y = 0; y < stripTop; ++y)
      for (int x = 0; x < bare.width; ++x) {
        const size_t k = size_t(y) * size_t(bare.width) + size_t(x);
        figurePixels += figure[k];
        if (figure[k]) {
          ASSERT_FALSE(inside(panel, x, y)) << "figure pixel in the HUD panel at " << x << "," << y;
        }
        if (text[k] && !inside(panel, x, y)) {
          ADD_FAILURE() << "HUD pixel outside its panel at " << x << "," << y;
        }
        if (text[k] && figure[k]) {
          ADD_FAILURE() << "HUD over the figure at " << x << "," << y;
        }
        textPixels += text[k] && inside(panel, x, y);
      }
    EXPECT_GT(figurePixels, 3000u) << "t = " << t;
    EXPECT_GT(textPixels, 3000u) << "t = " << t;
    const PixelBox want = v->projectedFigureBox();
    EXPECT_GE(want.x0, view.x0) << "t = " << t;
    EXPECT_LE(want.x1, view.x1) << "t = " << t;
    EXPECT_GE(want.y0, view.y0) << "t = " << t;
    EXPECT_LE(want.y1, view.y1) << "t = " << t;
    const PixelBox words = v->hudTextBox();
    EXPECT_TRUE(inside(panel, words.x0, words.y0) && inside(panel, words.x1, words.y1))
        << "t = " << t << " text " << words.x0 << "," << words.y0 << " " << words.x1 << "," << words.y1 << " panel "
        << panel.x0 << "," << panel.y0 << " " << panel.x1 << "," << panel.y1;
    // every line as drawn fits the panel's columns
    std::string line;
    for (const char c : v->hudShownText() + "\n") {
      if (c != '\n') {
        line += c;
        continue;
      }
      EXPECT_LE(line.size(), v->hudColumns()) << line;
      line.clear();
    }
  }
}

// The clips `pha timeline --json` plays at t, as (branch + 1, clip): branch 0 for the main
// sequence.
std::set<std::pair<int, std::string>> timelineClipsAt(const nlohmann::json& tl, double t) {
  std::set<std::pair<int, std::string>> out;
  for (const auto& c : tl["clips"]) {
    const double s = c["start"], e = s + double(c["seconds"]);
    if (t >= s && t < e) out.insert({c.contains("branch") ? int(c["branch"]) + 1 : 0, std::string(c["clip"])});
  }
  return out;
}

// The sample dance (samples/programs/dance/Dance.pha: a main sequence with two parallels of two
// branches each) at three times: before the first parallel, inside it, inside the second.
TEST(HudLanes, ParallelDanceHudAndStripAgainstTheTimeline) {
  requireDisplay();
  const std::string src = HANIM_SOURCE_DIR, pha = std::string(HANIM_BINARY_DIR) + "/pha/pha";
  const std::string dance = src + "/samples/programs/dance/Dance.pha", root = src + "/samples/programs";
  if (!hanim::test::fileExists(dance) || !hanim::test::fileExists(pha)) GTEST_SKIP() << "samples or pha missing";
  TempDir dir;
  const WalkingMira m = convertMira(dir.path());
  if (!m.skip.empty()) GTEST_SKIP() << m.skip;
  ASSERT_EQ(m.error, "");
  const auto r = hanim::test::run({pha, "timeline", dance, "--root", root, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json tl = nlohmann::json::parse(r.out);
  auto v = smallViewer({m.mesh}, 640, 480);
  v->setSourceFactory([&](const Figure& f, const PlaySettings& s) {
    return programSource({dance, root, "main", {}}, f, s);
  });
  EXPECT_NEAR(v->clock().length(), double(tl["seconds"]), 1e-9);
  // the strip: two rows (each parallel's two branches overlap in time), one block per clip
  const TimelineStrip& strip = v->timeline();
  EXPECT_EQ(strip.blockCount(), tl["clips"].size());
  EXPECT_EQ(strip.rows(), 2);
  // mid-clip times, away from transitions: idle; the first parallel's right_step and wave; the
  // second's knee_raise_left and arm_circles
  for (const double t : {0.5, 3.75, 9.5}) {
    const auto want = timelineClipsAt(tl, t);
    ASSERT_FALSE(want.empty()) << t;
    v->clock().seek(t);
    v->updateFrame();
    const HudInfo info = v->figure(0).source()->info(t);
    std::set<std::pair<int, std::string>> got;
    for (const HudClip& c : info.playing) got.insert({c.branch, c.clip});
    EXPECT_EQ(got, want) << "t = " << t;
    const std::string hud = v->hudText();
    std::set<int> rows;
    const std::vector<TimelineBlock> blocks = strip.blocksAt(t);
    EXPECT_EQ(blocks.size(), want.size()) << "t = " << t;
    for (const TimelineBlock& b : blocks) rows.insert(b.row);
    EXPECT_EQ(rows.size(), blocks.size()) << "t = " << t << ": the clips playing together are on different rows";
    for (const auto& [branch, clip] : want) {
      bool onStrip = false;  // a block under the cursor for this clip (labels: the qualified name)
      for (const TimelineBlock& b : blocks) onStrip = onStrip || b.label == clip;
      EXPECT_TRUE(onStrip) << clip << " at t = " << t;
      const std::string name = clip.substr(clip.rfind('.') + 1);
      if (branch == 0) {
        EXPECT_NE(hud.find("Clip: " + clip), std::string::npos) << hud;
        EXPECT_EQ(hud.find("Branch "), std::string::npos) << hud;
      } else {
        std::string joints;
        for (const auto& c : tl["clips"])
          if (c.contains("branch") && int(c["branch"]) + 1 == branch && std::string(c["clip"]) == clip) {
            for (const auto& j : c["joints"]) joints += (joints.empty() ? "" : " ") + std::string(j);
            break;
          }
        const std::string line = "Branch " + std::to_string(branch) + ": " + name + "  [" + joints + "]";
        EXPECT_NE(hud.find(line), std::string::npos) << line << "\n" << hud;
        EXPECT_NE(hud.find("Parallel: 2 branches"), std::string::npos) << hud;
      }
    }
  }
}

}  // namespace
}  // namespace hanim::viewer::test
