// `pha analyze`: pose gaps, angular-velocity jumps with and without blending, angular speed, root
// path, on programs whose figures are worked out by hand; the quality bar on a walk; the PNG plot.
#include "pha/analyze.h"
#include "pha/analyze_plot.h"

#include "core/ogre_xml.h"
#include "tests/pha/blend_support/blend_fixtures.h"
#include "tests/support/png_image.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::blendtest;

namespace {

// l_shoulder held at 0 deg for 2 s, then held at 30 deg for 2 s; automatic transition.
// R7.3: gap 30 deg, speeds 0 -> the 30 deg/s floor: T = 1 s, window [1.5, 2.5] (mode 2).
// Without blending the joint turns 30 deg in one 1/120 s frame: a velocity of 30 * 120 = 3600 deg/s
// between zeros, so the jump is 3600 deg/s. With cosine weights the angle is
// theta(x) = 30 x peak(x) before the joint and 30 - 30 (1 - x) peak(x) after, peak = 1/2 - 1/2 cos 2 pi x;
// theta'' at the joint is -/+ 30 * 1/2 * 2 pi^2 = -/+ 296 deg/s^2, so consecutive frame velocities
// differ by at most about 296 / 120 = 2.5 deg/s. The largest speed, theta' = 30 (peak + x pi sin 2 pi x),
// is about 50.5 deg/s near x = 0.35 (x = 0.35: 30 * (0.7939 + 0.8895) = 50.5).
Timeline heldPoses() {
  TimelineBuilder b;
  Clip a, c;
  a.name = "down";
  a.length = 1.0f;
  a.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 0.0}, {1.0f, 0.0}}));
  c.name = "up";
  c.length = 1.0f;
  c.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 30.0}, {1.0f, 30.0}}));
  b.play(b.clip(a), 2.0);
  b.play(b.clip(c), 2.0);
  return b.build();
}

TEST(Analyze, GapAndVelocityJumpsByHand) {
  const ProgramAnalysis a = analyzeProgram(heldPoses(), smallSkeleton(), {}, 120.0);
  ASSERT_EQ(a.transitions.size(), 1u);
  const TransitionAnalysis& t = a.transitions[0];
  EXPECT_NEAR(t.info.seconds, 1.0, 1e-9);
  EXPECT_EQ(t.info.origin, TransitionOrigin::Auto);
  EXPECT_NEAR(t.gapMeanDeg, 30.0, 1e-3);
  EXPECT_NEAR(t.gapMaxDeg, 30.0, 1e-3);
  EXPECT_EQ(t.gapJoint, "l_shoulder");
  ASSERT_EQ(t.joints.size(), 1u);
  EXPECT_NEAR(t.joints[0].gapDeg, 30.0, 1e-3);
  EXPECT_NEAR(t.jumpWithout, 3600.0, 5.0);
  EXPECT_GT(t.jumpWith, 1.5);
  EXPECT_LT(t.jumpWith, 3.5);
  EXPECT_NEAR(a.maxAngularSpeed, 50.5, 1.0);
  EXPECT_EQ(a.maxSpeedJoint, "l_shoulder");
  EXPECT_LT(a.maxFrameTurnDeg, 0.5);  // 50.5 deg/s / 120 fps = 0.42 deg per frame
}

// Root path: five strides of 0.7 m with a 2 cm bob: ten straight pieces of sqrt(0.35^2 + 0.02^2)
// = 0.3505710 m -> 3.505710 m (the keys at 0, 0.5, 1 s fall on frames, so the polyline is exact).
TEST(Analyze, RootPathLengthOfFiveStrides) {
  TimelineBuilder b;
  Clip walk;
  walk.name = "walk";
  walk.length = 1.0f;
  Track t;
  t.bone = "humanoid_root";
  for (auto [time, z, y] :
       std::vector<std::tuple<float, float, float>>{{0.0f, 0.0f, 0.9f}, {0.5f, 0.35f, 0.88f}, {1.0f, 0.7f, 0.9f}}) {
    Key k;
    k.time = time;
    k.pose.translation = glm::vec3(0.0f, y, z);
    t.keys.push_back(k);
  }
  walk.tracks.push_back(t);
  const uint32_t w = b.clip(walk);
  for (int i = 0; i < 5; ++i) b.play(w, 1.0);
  const ProgramAnalysis a = analyzeProgram(b.build(), smallSkeleton(), {}, 120.0);
  EXPECT_NEAR(a.rootPathLength, 3.505710, 1e-4);
}

// A walk made of two step clips by different authors, repeated three times: each step ends 10 deg
// away from where the other starts at the hips (left -> right), while right -> left joins exactly.
Timeline twoAuthorWalk() {
  TimelineBuilder b;
  Clip left, right;
  left.name = "left_step";
  left.length = 1.0f;
  left.tracks.push_back(rotXTrack("l_hip", {{0.0f, 0.0}, {0.5f, 25.0}, {1.0f, 10.0}}));
  left.tracks.push_back(rotXTrack("r_hip", {{0.0f, 0.0}, {0.5f, -10.0}, {1.0f, -5.0}}));
  left.tracks.push_back(rotXTrack("l_knee", {{0.0f, 0.0}, {0.5f, 30.0}, {1.0f, 5.0}}));
  right.name = "right_step";
  right.length = 1.2f;
  right.tracks.push_back(rotXTrack("l_hip", {{0.0f, 20.0}, {0.6f, -10.0}, {1.2f, 0.0}}));
  right.tracks.push_back(rotXTrack("r_hip", {{0.0f, 5.0}, {0.6f, 25.0}, {1.2f, 0.0}}));
  right.tracks.push_back(rotXTrack("l_knee", {{0.0f, 15.0}, {0.6f, 0.0}, {1.2f, 0.0}}));
  const uint32_t l = b.clip(left), r = b.clip(right);
  for (int i = 0; i < 3; ++i) {
    b.play(l, 0.8);
    b.play(r, 0.8);
  }
  return b.build();
}

// The quality bar: the largest angular-velocity jump across any transition with blending
// is at most half of the largest without it, for every transition that has a length too; no joint
// turns more than 20 deg between two frames at 120 fps (a long-way turn or a snap would).
TEST(Analyze, QualityOnAWalkOfTwoSteps) {
  const ProgramAnalysis a = analyzeProgram(twoAuthorWalk(), smallSkeleton(), {}, 120.0);
  ASSERT_EQ(a.transitions.size(), 5u);
  double maxWith = 0.0, maxWithout = 0.0;
  int blended = 0;
  for (const TransitionAnalysis& t : a.transitions) {
    maxWith = std::max(maxWith, t.jumpWith);
    maxWithout = std::max(maxWithout, t.jumpWithout);
    EXPECT_LE(t.jumpWith, t.jumpWithout + 1e-6);
    if (t.info.seconds > 0.0) {
      ++blended;
      EXPECT_LE(t.jumpWith, 0.5 * t.jumpWithout) << t.fromClip << " -> " << t.toClip << " at " << t.info.joint;
      EXPECT_GT(t.gapMeanDeg, 0.5);
    }
  }
  EXPECT_EQ(blended, 3);  // the three left -> right joints (10 deg gaps); right -> left joins exactly
  EXPECT_LE(maxWith, 0.5 * maxWithout);
  EXPECT_LE(a.maxFrameTurnDeg, 20.0);
  EXPECT_LT(a.maxFrameTurnDeg, 180.0);
}

// The same bar on the sample walk program (samples/programs/Walks.pha, X3D clips converted on the
// fly) on the sample humanoid Mira converted by x3d2ogre: every transition with a length at least
// halves the jump, none makes it worse, and no frame-to-frame turn exceeds 180 deg. (The sample's
// step clips join seamlessly, so most boundaries compute length 0 by R7.3's 0.5 deg rule; only the
// turns get transitions.)
TEST(Analyze, QualityOnTheSampleWalkProgram) {
  const std::string src = HANIM_SOURCE_DIR;
  const std::string x3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
  const std::string pha = std::string(HANIM_BINARY_DIR) + "/pha/pha";
  if (!test::fileExists(x3d2ogre) || !test::fileExists(pha) || !test::fileExists(src + "/samples/humanoids/Mira.x3d"))
    GTEST_SKIP() << "x3d2ogre, pha or the sample humanoid is missing";
  test::TempDir dir;
  test::RunResult r = test::run({x3d2ogre, src + "/samples/humanoids/Mira.x3d", "-o", dir.path()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = test::run(
      {pha, "analyze", src + "/samples/programs/Walks.pha", "--model", dir.file("Mira.skeleton.xml"), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j["transitions"].empty());
  int blended = 0;
  for (const auto& t : j["transitions"]) {
    const double with = t["velocityJump"]["withBlending"], without = t["velocityJump"]["withoutBlending"];
    EXPECT_LE(with, without + 1e-3) << t.dump();
    if (double(t["seconds"]) > 0.0) {
      ++blended;
      EXPECT_LE(with, 0.5 * without + 1e-3) << t.dump();
    }
  }
  EXPECT_GE(blended, 3);
  EXPECT_LT(double(j["maxFrameTurnDeg"]), 180.0);
  EXPECT_GT(double(j["rootPathLength"]), 5.0);  // root motion: the figure walks on (§8)
}

TEST(Analyze, JsonShapeAndPlot) {
  const Timeline tl = heldPoses();
  const ProgramAnalysis a = analyzeProgram(tl, smallSkeleton(), {}, 60.0);
  const nlohmann::json j = nlohmann::json::parse(analysisJson(a, tl));
  EXPECT_EQ(j["procedure"], "main");
  EXPECT_EQ(j["transitions"][0]["origin"], "auto");
  EXPECT_NEAR(double(j["transitions"][0]["seconds"]), 1.0, 1e-9);
  EXPECT_NEAR(double(j["transitions"][0]["poseGap"]["meanDeg"]), 30.0, 1e-3);
  EXPECT_EQ(j["transitions"][0]["from"], "lib.Clips.down");
  PlotOptions o;
  o.width = 400;
  o.height = 300;
  const Plot p = plotProgram(tl, smallSkeleton(), {}, o);
  EXPECT_EQ(p.png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR width and height, big-endian.
  auto be = [&](size_t at) {
    return (uint32_t(uint8_t(p.png[at])) << 24) | (uint32_t(uint8_t(p.png[at + 1])) << 16) |
           (uint32_t(uint8_t(p.png[at + 2])) << 8) | uint32_t(uint8_t(p.png[at + 3]));
  };
  EXPECT_EQ(be(16), 400u);
  EXPECT_EQ(be(20), 300u);
  EXPECT_EQ(p.joints, std::vector<std::string>{"l_shoulder"});
  EXPECT_EQ(plotProgram(tl, smallSkeleton(), {}, o).png, p.png);  // deterministic
  // Python's zlib (an independent inflater) reads it, when python3 is there.
  test::TempDir dir;
  test::writeText(dir.file("p.png"), p.png);
  const test::RunResult r = test::run(
      {"python3", "-c",
       "import "
       "sys,zlib,struct\nd=open(sys.argv[1],'rb').read()\ni=d.index(b'IDAT')\nn=struct.unpack('>I',d[i-4:i])[0]\n"
       "print(len(zlib.decompress(d[i+4:i+4+n])))",
       dir.file("p.png")});
  if (r.exitCode == 0) {
    EXPECT_EQ(r.out, std::to_string(300 * (400 * 3 + 1)) + "\n");
  }
}

// What a reader needs (issue: a plot people can read): a title naming the program and the model,
// both axes labelled with units, a legend with the joint names, the panels named, the transition
// numbered as in the table; every text inside the picture, none over another, each drawn in ink
// that the PNG (decoded by libpng) really holds.
TEST(AnalyzePlot, TitleAxesLegendPanelsAndNumbers) {
  const Timeline tl = heldPoses();
  PlotOptions o;  // the default size, 1200 x 640
  o.model = "small.skeleton.xml";
  const Plot p = plotProgram(tl, smallSkeleton(), {}, o);
  const test::RgbImage img = test::decodePng(p.png);
  ASSERT_EQ(img.width, 1200);
  ASSERT_EQ(img.height, 640);
  EXPECT_LT(p.png.size(), 300u * 1024u);
  auto texts = [&](const std::string& role) {
    std::vector<std::string> out;
    for (const PlotText& t : p.texts)
      if (t.role == role) out.push_back(t.text);
    return out;
  };
  ASSERT_EQ(texts("title").size(), 1u);
  EXPECT_NE(texts("title")[0].find("small.skeleton.xml"), std::string::npos) << texts("title")[0];
  EXPECT_NE(texts("title")[0].find("procedure main"), std::string::npos) << texts("title")[0];
  const std::vector<std::string> axes = texts("axis");  // the angle axis once per panel, the time axis once
  EXPECT_EQ(std::count(axes.begin(), axes.end(), "angle from bind pose (deg)"), 2);
  EXPECT_EQ(std::count(axes.begin(), axes.end(), "program time (s)"), 1);
  const std::vector<std::string> legend = texts("legend");
  ASSERT_FALSE(legend.empty());
  EXPECT_EQ(legend[0], "l_shoulder");  // the one joint that turns, named beside its colour
  EXPECT_EQ(p.joints, std::vector<std::string>{"l_shoulder"});
  const std::vector<std::string> panels = texts("panel");
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[0].rfind("blended", 0), 0u) << panels[0];
  EXPECT_EQ(panels[1], "without transitions");
  // The one transition (window [1.5, 2.5] s) is number 1, drawn over its middle in both panels.
  ASSERT_EQ(p.marks.size(), 2u);
  for (int panel = 0; panel < 2; ++panel) {
    const PlotTransitionMark& m = p.marks[size_t(panel)];
    EXPECT_EQ(m.number, 1);
    EXPECT_EQ(m.panel, panel);
    EXPECT_NEAR(m.time, 2.0, 1e-9);
    const double x = p.plotLeft + (p.plotRight - p.plotLeft) * (2.0 - p.t0) / (p.t1 - p.t0);
    EXPECT_NEAR(0.5 * (m.label.x0 + m.label.x1), x, 4.0);
    EXPECT_LT(m.label.y1, p.panelTop[panel]);  // above its panel's frame
    EXPECT_GT(m.label.y0, panel ? p.panelBottom[0] : 0);
  }
  // Every text inside the picture, no two overlapping, each with dark ink in its box.
  for (size_t i = 0; i < p.texts.size(); ++i) {
    const PlotText& a = p.texts[i];
    EXPECT_GE(a.x0, 0) << a.text;
    EXPECT_GE(a.y0, 0) << a.text;
    EXPECT_LT(a.x1, img.width) << a.text;
    EXPECT_LT(a.y1, img.height) << a.text;
    for (size_t k = i + 1; k < p.texts.size(); ++k) {
      const PlotText& b = p.texts[k];
      const bool overlap = a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
      EXPECT_FALSE(overlap) << "'" << a.text << "' and '" << b.text << "'";
    }
    int dark = 0;
    for (int y = std::max(0, a.y0); y <= std::min(img.height - 1, a.y1); ++y)
      for (int x = std::max(0, a.x0); x <= std::min(img.width - 1, a.x1); ++x)
        if (img.at(x, y)[0] + img.at(x, y)[1] + img.at(x, y)[2] < 3 * 128) ++dark;
    EXPECT_GE(dark, int(a.text.size())) << a.text;  // at least a pixel of ink per character
  }
}

// --from/--to: the table keeps the transitions of the range, with the whole program's numbers,
// and says how many it kept, so that the trimmed plot and table agree.
TEST(AnalyzePlot, TrimmedTableKeepsTheNumbersOfTheWholeProgram) {
  const Timeline tl = heldPoses();
  ProgramAnalysis a = analyzeProgram(tl, smallSkeleton(), {}, 60.0);
  ASSERT_EQ(a.transitions.size(), 1u);
  EXPECT_EQ(a.transitions[0].number, 1);
  ProgramAnalysis before = a;
  trimAnalysis(before, 0.0, 1.0);  // the window [1.5, 2.5] lies after the range
  EXPECT_TRUE(before.transitions.empty());
  EXPECT_NE(analysisTable(before).find("transitions in [0.000, 1.000] s: 0 of 1"), std::string::npos)
      << analysisTable(before);
  trimAnalysis(a, 2.4, 3.0);  // the range meets the window's end
  ASSERT_EQ(a.transitions.size(), 1u);
  EXPECT_EQ(a.transitions[0].number, 1);
  const nlohmann::json j = nlohmann::json::parse(analysisJson(a, tl));
  EXPECT_EQ(j["range"]["transitions"], 1);
  EXPECT_EQ(j["transitions"][0]["number"], 1);
  PlotOptions o;
  o.from = 0.0;
  o.to = 1.0;
  EXPECT_TRUE(plotProgram(tl, smallSkeleton(), {}, o).marks.empty());  // the plot of [0, 1] numbers none
  o.from = 2.4;
  o.to = 3.0;
  const Plot p = plotProgram(tl, smallSkeleton(), {}, o);
  ASSERT_FALSE(p.marks.empty());
  EXPECT_EQ(p.marks[0].number, 1);
  EXPECT_NEAR(p.marks[0].time, 0.5 * (2.4 + 2.5), 1e-9);  // the middle of the window's part in range
}

// `pha analyze --plot` on the sample walk and the sample humanoid: a PNG under 300 KB at the
// default size that libpng reads, 1200 x 640.
TEST(AnalyzePlot, SampleWalkPlotIsSmall) {
  const std::string src = HANIM_SOURCE_DIR;
  const std::string x3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
  const std::string pha = std::string(HANIM_BINARY_DIR) + "/pha/pha";
  if (!test::fileExists(x3d2ogre) || !test::fileExists(pha) || !test::fileExists(src + "/samples/humanoids/Mira.x3d"))
    GTEST_SKIP() << "x3d2ogre, pha or the sample humanoid is missing";
  test::TempDir dir;
  test::RunResult r = test::run({x3d2ogre, src + "/samples/humanoids/Mira.x3d", "-o", dir.path()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = test::run({pha, "analyze", src + "/samples/programs/Walks.pha", "--model", dir.file("Mira.skeleton.xml"),
                 "--plot", dir.file("walk.png")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string png = test::readText(dir.file("walk.png"));
  EXPECT_LT(png.size(), 300u * 1024u);
  const test::RgbImage img = test::decodePng(png);
  EXPECT_EQ(img.width, 1200);
  EXPECT_EQ(img.height, 640);
}

}  // namespace
