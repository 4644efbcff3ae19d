// bvh2hanim's output plays in view3dscene (viewers.md §6): a hand-made capture whose left arm
// swings from straight out (frame 0) to hanging down (frames 5-10) and nothing else moves,
// converted with its mannequin shapes, rendered by view3dscene at t = 0 and t = 0.7 s from the
// file's own Viewpoint. Where the forearm lies at t = 0 the pictures differ; where the right
// forearm and the legs are they do not. view3dscene prints no error or warning about the file.
//
// Where things are, worked out from the capture: 175 cm tall, cm units (bvh2hanim infers them
// from the height), standing on Y = 0 in frame 0, so the hips are at 0.95 m, the shoulders at
// 0.95 + 0.10 + 0.35 = 1.40 m, the left shoulder joint at X = 0.05 + 0.12 = 0.17 m, the elbow at
// 0.45 m, the wrist at 0.70 m (the figure's left is +X). The Viewpoint is at (0, 0.95, 4.2) looking
// down -Z with X3D's default field of view pi/4, so in a 400 x 400 picture a point (X, Y, 0) is at
// column 200 + X * f, row 200 - (Y - 0.95) * f, f = 200 / (4.2 * tan(pi/8)) = 114.9 pixels per m.
#include "tests/support/png_image.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace hanim::test;

namespace {

const std::string kBvh2hanim = std::string(HANIM_BINARY_DIR) + "/converters/bvh2hanim";

/// A Biovision-named figure (the proportions of test_figure.h), every rotation 0 but the left
/// shoulder's Z rotation: 0 at frame 0, -90 degrees (the arm down) from frame 5 to frame 10.
std::string armSwingBvh() {
  struct J {
    const char* name;
    int depth;
    double x, y, z;
    double sx, sy, sz;  // End Site offset, when not all 0
  };
  const J joints[] = {
      {"Hips", 0, 0, 0, 0, 0, 0, 0},          {"Chest", 1, 0, 10, 0, 0, 0, 0},
      {"Neck", 2, 0, 40, 0, 0, 0, 0},         {"Head", 3, 0, 12, 0, 0, 18, 0},
      {"LeftCollar", 2, 5, 35, 0, 0, 0, 0},   {"LeftShoulder", 3, 12, 0, 0, 0, 0, 0},
      {"LeftElbow", 4, 28, 0, 0, 0, 0, 0},    {"LeftWrist", 5, 25, 0, 0, 15, 0, 0},
      {"RightCollar", 2, -5, 35, 0, 0, 0, 0}, {"RightShoulder", 3, -12, 0, 0, 0, 0, 0},
      {"RightElbow", 4, -28, 0, 0, 0, 0, 0},  {"RightWrist", 5, -25, 0, 0, -15, 0, 0},
      {"LeftHip", 1, 9, -5, 0, 0, 0, 0},      {"LeftKnee", 2, 0, -42, 0, 0, 0, 0},
      {"LeftAnkle", 3, 0, -40, 0, 0, -8, 12}, {"RightHip", 1, -9, -5, 0, 0, 0, 0},
      {"RightKnee", 2, 0, -42, 0, 0, 0, 0},   {"RightAnkle", 3, 0, -40, 0, 0, -8, 12},
  };
  const size_t n = sizeof joints / sizeof joints[0];
  std::ostringstream t;
  t << "HIERARCHY\n";
  for (size_t i = 0; i < n; ++i) {
    const J& j = joints[i];
    const std::string ind(size_t(j.depth), ' ');
    t << ind << (i ? "JOINT " : "ROOT ") << j.name << "\n" << ind << "{\n";
    t << ind << " OFFSET " << j.x << " " << j.y << " " << j.z << "\n";
    t << ind
      << (i ? " CHANNELS 3 Zrotation Xrotation Yrotation\n"
            : " CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
    const int next = i + 1 < n ? joints[i + 1].depth : 0;
    if (next > j.depth) continue;  // a child follows
    t << ind << " End Site\n"
      << ind << " {\n"
      << ind << "  OFFSET " << j.sx << " " << j.sy << " " << j.sz << "\n"
      << ind << " }\n";
    for (int d = j.depth; d >= next; --d) t << std::string(size_t(d), ' ') << "}\n";
  }
  const int frames = 11;
  t << "MOTION\nFrames: " << frames << "\nFrame Time: 0.1\n";
  for (int f = 0; f < frames; ++f) {
    for (size_t i = 0; i < n; ++i) {
      const double z = std::string(joints[i].name) == "LeftShoulder" ? -90.0 * std::min(f, 5) / 5.0 : 0.0;
      t << (i ? " " : "") << (i ? "" : "0 0 0 ") << z << " 0 0";
    }
    t << "\n";
  }
  return t.str();
}

/// The share of pixels in [x0, x1] x [y0, y1] whose colours differ by more than 24 in a channel.
double changedShare(const RgbImage& a, const RgbImage& b, int x0, int y0, int x1, int y1) {
  int changed = 0, all = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const uint8_t *p = a.at(x, y), *q = b.at(x, y);
      bool d = false;
      for (int c = 0; c < 3; ++c) d = d || std::abs(int(p[c]) - int(q[c])) > 24;
      changed += d;
      ++all;
    }
  return double(changed) / all;
}

TEST(Bvh2hanimView3dscene, TheArmSwingPlaysWhereTheCaptureMovesIt) {
  if (run({"sh", "-c", "command -v view3dscene && command -v xvfb-run"}).exitCode != 0)
    GTEST_SKIP() << "view3dscene or xvfb-run not installed (scripts/install-deps.sh)";
  TempDir dir;
  writeText(dir.file("Swing.bvh"), armSwingBvh());
  const RunResult conv = run({kBvh2hanim, dir.file("Swing.bvh"), "-o", dir.path()});
  ASSERT_EQ(conv.exitCode, 0) << conv.err;
  std::vector<RgbImage> shots;
  for (const char* t : {"0", "0.7"}) {
    const std::string out = dir.file(std::string("shot") + t + ".png");
    const RunResult r =
        run({"xvfb-run", "-a", "view3dscene", dir.file("Swing.x3d"), "--screenshot", t, out, "--geometry", "400x400"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(fileExists(out)) << r.err;
    EXPECT_EQ(r.err.find("Error"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("Warning"), std::string::npos) << r.err;
    shots.push_back(decodePng(readText(out)));
    ASSERT_EQ(shots.back().width, 400);
    ASSERT_EQ(shots.back().height, 400);
  }
  const double f = 200.0 / (4.2 * std::tan(M_PI / 8.0));
  auto column = [&](double x) { return int(std::lround(200.0 + x * f)); };
  auto row = [&](double y) { return int(std::lround(200.0 - (y - 0.95) * f)); };
  // the left forearm at t = 0 (elbow to wrist, at shoulder height): gone at t = 0.7
  EXPECT_GT(changedShare(shots[0], shots[1], column(0.5), row(1.42), column(0.66), row(1.38)), 0.9);
  // where it hangs at t = 0.7 (below the shoulder, beside the chest): new
  EXPECT_GT(changedShare(shots[0], shots[1], column(0.15), row(1.15), column(0.19), row(1.0)), 0.9);
  // the right forearm and the legs stay
  EXPECT_LT(changedShare(shots[0], shots[1], column(-0.66), row(1.42), column(-0.5), row(1.38)), 0.02);
  EXPECT_LT(changedShare(shots[0], shots[1], column(-0.12), row(0.8), column(0.12), row(0.1)), 0.02);
}

}  // namespace
