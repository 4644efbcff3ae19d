// The acceptance of bvh2hanim: an independent BVH evaluator (tests/converters/support/
// bvh_evaluator.h: its own tokeniser, 4x4 matrices) gives every joint's world position per frame;
// the converted humanoid, converted again by the real x3d2ogre and posed by OGRE itself
// (libOgreMain, tests/support/ogre_oracle.h), must put the joint the report names for each BVH
// joint at the same place within 0.1 % of the figure's height, at five frames of every corpus
// capture and of hand-made captures covering each rotation channel order. Positions are compared
// relative to the root in frame 0, in metres (the report's scale) and +Y up (the report's turns).
// The X3D file itself passes hanim-validate with no error, the independent X3D evaluator
// (tests/converters/support/x3d_evaluator.h) puts its joints at the same places, view3dscene's
// reader (tovrmlx3d) reads it, and the figure stands on Y = 0 in frame 0 (its lowest joint or End
// Site) and in its default pose.
#include "tests/converters/bvh2hanim/test_figure.h"
#include "tests/converters/support/bvh_evaluator.h"
#include "tests/converters/support/x3d_evaluator.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <map>
#include <sstream>

using namespace hanim;
using namespace hanim::test;

namespace {

const std::string kBvh2hanim = std::string(HANIM_BINARY_DIR) + "/converters/bvh2hanim";
const std::string kX3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
const std::string kValidate = std::string(HANIM_BINARY_DIR) + "/converters/hanim-validate";

/// Converts `bvhPath` (stem `stem`) and checks OGRE's poses against the evaluator.
void checkAgainstOgre(const std::string& bvhPath, const std::string& stem) {
  TempDir dir;
  const RunResult conv = run({kBvh2hanim, bvhPath, "-o", dir.file("x3d"), "--report", "json"});
  ASSERT_EQ(conv.exitCode, 0) << conv.err;
  const nlohmann::json report = nlohmann::json::parse(conv.out)["files"][0];
  const std::string x3d = dir.file("x3d/" + stem + ".x3d");
  ASSERT_EQ(report["output"], x3d);

  const RunResult valid = run({kValidate, x3d});
  EXPECT_EQ(valid.exitCode, 0) << valid.out << valid.err;
  EXPECT_EQ(valid.err.find("error:"), std::string::npos) << valid.err;

  const RunResult ogreConv = run({kX3d2ogre, x3d, "-o", dir.file("ogre"), "--binary"});
  ASSERT_EQ(ogreConv.exitCode, 0) << ogreConv.err;

  const BvhEvaluator ev(readText(bvhPath));
  ASSERT_EQ(report["frames"].get<int>(), ev.frames());
  const double scale = report["scale"], height = report["height"], frameTime = report["frameTime"];
  ASSERT_GT(height, 0.5);
  glm::dmat3 turn(1.0);
  if (report["turned"].get<bool>()) turn = glm::dmat3(glm::rotate(glm::dmat4(1.0), -M_PI / 2, glm::dvec3(1, 0, 0)));
  if (report["facedBack"].get<bool>())
    turn = glm::dmat3(glm::rotate(glm::dmat4(1.0), M_PI, glm::dvec3(0, 1, 0))) * turn;

  std::map<std::string, std::string> hanimOf;
  for (const auto& j : report["joints"]) hanimOf[j["bvh"]] = j["hanim"];
  ASSERT_EQ(hanimOf.size(), ev.joints().size());

  OgreOracle ogre(dir.file("ogre"));
  auto pose = [&](int frame) {
    std::map<std::string, glm::dvec3> at;
    for (const OgreBone& b : ogre.pose(stem + ".skeleton", {{stem, float(frame * frameTime), 1.0f}}))
      at[b.name] = b.position;
    return at;
  };
  const std::map<std::string, glm::dvec3> ogre0 = pose(0);
  ASSERT_TRUE(ogre0.count("humanoid_root"));
  const glm::dvec3 bvhRoot0 = ev.jointPositions(0)[0];
  // where the capture's frame 0 lands: OGRE's root minus the turned, scaled BVH root
  const glm::dvec3 shift = ogre0.at("humanoid_root") - scale * (turn * bvhRoot0);

  const int n = ev.frames();
  const int frames[] = {0, n / 4, n / 2, (3 * n) / 4, n - 1};
  // the X3D file read by the independent X3D evaluator (its own reading of joints, interpolators
  // and ROUTEs) gives the same places, joint for joint
  const X3dEvaluator x3dEval(x3d);
  ASSERT_EQ(x3dEval.clips().size(), 1u);
  EXPECT_EQ(x3dEval.clips()[0].name, stem);
  std::map<std::string, size_t> x3dIndex;
  for (size_t j = 0; j < x3dEval.joints().size(); ++j) x3dIndex[x3dEval.joints()[j].name] = j;
  // and view3dscene's reader (tovrmlx3d) reads it with no complaint but the one it makes of H-Anim
  // 2.0's loa field, which its X3D 3 node set lacks
  if (run({"sh", "-c", "command -v tovrmlx3d"}).exitCode == 0) {
    const RunResult t = run({"tovrmlx3d", x3d, "--encoding", "classic"});
    EXPECT_EQ(t.exitCode, 0) << t.err;
    std::istringstream lines(t.err);
    for (std::string line; std::getline(lines, line);)
      if (line.find("Warning") != std::string::npos)
        EXPECT_NE(line.find("\"loa\" in node \"HAnimHumanoid\""), std::string::npos) << line;
  }
  double worst = 0.0;
  for (int frame : frames) {
    const std::vector<glm::dvec3> viaX3d = x3dEval.jointPositions(0, frame * frameTime);
    const std::map<std::string, glm::dvec3> at = frame == 0 ? ogre0 : pose(frame);
    const std::vector<glm::dvec3> bvh = ev.jointPositions(frame);
    for (size_t j = 0; j < ev.joints().size(); ++j) {
      const std::string& name = hanimOf[ev.joints()[j].name];
      ASSERT_TRUE(at.count(name)) << name;
      const glm::dvec3 expected = scale * (turn * bvh[j]) + shift;
      const double d = glm::length(at.at(name) - expected);
      worst = std::max(worst, d);
      EXPECT_LE(d, 0.001 * height) << stem << " frame " << frame << " joint " << ev.joints()[j].name << " (" << name
                                   << ")";
      ASSERT_TRUE(x3dIndex.count(name)) << name;
      EXPECT_LE(glm::length(viaX3d[x3dIndex.at(name)] - expected), 0.001 * height)
          << stem << " (X3D evaluator) frame " << frame << " joint " << name;
    }
  }
  ::testing::Test::RecordProperty("worst_metres", std::to_string(worst));

  // frame 0 stands on Y = 0: its lowest joint or End Site
  double lowest = 1e300;
  for (const glm::dvec3& p : ev.jointPositions(0)) lowest = std::min(lowest, (scale * (turn * p) + shift).y);
  for (const glm::dvec3& p : ev.sitePositions(0)) lowest = std::min(lowest, (scale * (turn * p) + shift).y);
  EXPECT_NEAR(lowest, 0.0, 1e-5);
  // and so does the default pose (OGRE's bind pose: no animation)
  double restLowest = 1e300;
  for (const OgreBone& b : ogre.pose(stem + ".skeleton", {})) restLowest = std::min(restLowest, b.position.y);
  EXPECT_GE(restLowest, -1e-6);
}

}  // namespace

TEST(Bvh2hanimOgre, CorpusCapturesAgreeWithTheIndependentEvaluator) {
  int seen = 0;
  for (const char* name : {"ad_cmu1_jumping_jacks", "ad_fair1_dab"}) {
    const std::string path = corpusFile(std::string("bvh/") + name + ".bvh");
    if (path.empty()) continue;
    ++seen;
    SCOPED_TRACE(name);
    checkAgainstOgre(path, name);
  }
  if (seen == 0) GTEST_SKIP() << "corpus not available";
}

class ChannelOrder : public ::testing::TestWithParam<int> {};

TEST_P(ChannelOrder, HandMadeCaptureAgreesWithTheIndependentEvaluator) {
  // joint i of the figure uses order (first + i) % 6: every order on the root, the spine, the arms
  // and the legs across the six files; odd files give the chest position channels too, even ones
  // are written with CRLF line ends
  TestFigureOptions o;
  o.firstOrder = GetParam();
  o.frames = 9;
  o.chestPositions = GetParam() % 2 == 1;
  o.crlf = GetParam() % 2 == 0;
  o.tabs = GetParam() < 3;
  TempDir dir;
  const std::string stem = "order" + std::to_string(GetParam());
  writeText(dir.file(stem + ".bvh"), testFigureBvh(o));
  checkAgainstOgre(dir.file(stem + ".bvh"), stem);
}

INSTANTIATE_TEST_SUITE_P(EveryOrder, ChannelOrder, ::testing::Range(0, 6));

TEST(Bvh2hanimOgre, A120FpsCaptureKeepsItsFrameTime) {
  TestFigureOptions o;
  o.frames = 240;
  o.frameTime = 1.0 / 120.0;
  o.amplitude = 10.0;
  TempDir dir;
  writeText(dir.file("fast.bvh"), testFigureBvh(o));
  checkAgainstOgre(dir.file("fast.bvh"), "fast");
}
