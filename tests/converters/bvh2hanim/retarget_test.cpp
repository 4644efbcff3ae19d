// bvh2hanim --model: a capture retargeted onto each sample humanoid, judged by OGRE itself
// (x3d2ogre --binary, libOgreMain) against the capture converted without a model (whose OGRE poses
// the agreement test checks against the independent BVH evaluator):
// - the result is the model's skeleton (same joints, same default pose) and validates;
// - the limbs keep the capture's directions: every bone hip->knee, knee->ankle, shoulder->elbow,
//   elbow->wrist points where the capture's does within 1 degree in every frame, so the joint
//   angles are the capture's whatever the model's rest pose (the hand-made capture is in T-pose,
//   the samples in I-pose);
// - the feet stay on the ground within 2 cm in the frames where the capture's are on the ground;
// - --clips-only writes the motion without the mannequin.
#include "core/ogre_xml.h"
#include "tests/converters/bvh2hanim/test_figure.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>

using namespace hanim;
using namespace hanim::test;

namespace {

const std::string kBvh2hanim = std::string(HANIM_BINARY_DIR) + "/converters/bvh2hanim";
const std::string kX3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
const std::string kValidate = std::string(HANIM_BINARY_DIR) + "/converters/hanim-validate";
const std::string kSamples = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/";

using Pose = std::map<std::string, glm::dvec3>;

struct Posed {
  std::unique_ptr<OgreOracle> ogre;
  std::string skeleton, clip;
  Pose at(double t) const {
    Pose p;
    for (const OgreBone& b : ogre->pose(skeleton, {{clip, float(t), 1.0f}})) p[b.name] = b.position;
    return p;
  }
  Pose rest() const {
    Pose p;
    for (const OgreBone& b : ogre->pose(skeleton, {})) p[b.name] = b.position;
    return p;
  }
};

/// Converts `x3d` to binary OGRE in `dir` and opens it.
Posed open(const std::string& x3d, const std::string& dir, const std::string& stem) {
  const RunResult r = run({kX3d2ogre, x3d, "-o", dir, "--binary", "--clips-only"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  Posed p;
  p.ogre = std::make_unique<OgreOracle>(dir);
  p.skeleton = stem + ".skeleton";
  p.clip = stem;
  return p;
}

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)));
}

void checkRetarget(const std::string& bvh, const std::string& stem, const std::string& model) {
  SCOPED_TRACE(stem + " on " + model);
  TempDir dir;
  RunResult r = run({kBvh2hanim, bvh, "-o", dir.file("own"), "--report", "json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json own = nlohmann::json::parse(r.out)["files"][0];
  r = run({kBvh2hanim, bvh, "-o", dir.file("on"), "--model", kSamples + model + ".x3d", "--report", "json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json on = nlohmann::json::parse(r.out)["files"][0];
  EXPECT_NE(r.err.find("[bvh.retarget]"), std::string::npos) << r.err;
  const RunResult v = run({kValidate, dir.file("on/" + stem + ".x3d")});
  EXPECT_EQ(v.exitCode, 0) << v.out << v.err;

  const Posed capture = open(dir.file("own/" + stem + ".x3d"), dir.file("own-ogre"), stem);
  const Posed target = open(dir.file("on/" + stem + ".x3d"), dir.file("on-ogre"), stem);
  // the model's own skeleton: the same joints in the same default pose
  ASSERT_EQ(run({kX3d2ogre, kSamples + model + ".x3d", "-o", dir.file("model"), "--clips-only"}).exitCode, 0);
  const SkeletonFile modelSk = readSkeletonXmlFile(dir.file("model/" + model + ".skeleton.xml"));
  const Pose modelRest = target.rest();
  ASSERT_EQ(modelRest.size(), modelSk.skeleton.bones.size());
  const std::vector<Transform> bind = modelSk.skeleton.bindModel();
  for (size_t b = 0; b < bind.size(); ++b) {
    const std::string& name = modelSk.skeleton.bones[b].name;
    ASSERT_TRUE(modelRest.count(name)) << name;
    EXPECT_NEAR(glm::length(modelRest.at(name) - glm::dvec3(bind[b].translation)), 0.0, 1e-5) << name;
  }

  const int frames = on["frames"];
  const double frameTime = on["frameTime"];
  const Pose captureRest = capture.rest();
  const char* feet[] = {"l_talocrural", "r_talocrural"};
  const std::pair<const char*, const char*> bones[] = {
      {"l_hip", "l_knee"},       {"l_knee", "l_talocrural"},   {"r_hip", "r_knee"},       {"r_knee", "r_talocrural"},
      {"l_shoulder", "l_elbow"}, {"l_elbow", "l_radiocarpal"}, {"r_shoulder", "r_elbow"}, {"r_elbow", "r_radiocarpal"}};
  double worstAngle = 0.0, worstFoot = 0.0;
  int planted = 0;
  for (int f = 0; f < frames; f += std::max(1, frames / 40)) {
    const Pose c = capture.at(f * frameTime), m = target.at(f * frameTime);
    for (const auto& [from, to] : bones) {
      if (!c.count(from) || !c.count(to) || !m.count(from) || !m.count(to)) continue;
      const double a = angleDeg(c.at(to) - c.at(from), m.at(to) - m.at(from));
      worstAngle = std::max(worstAngle, a);
      EXPECT_LE(a, 1.0) << "frame " << f << " " << from << "->" << to;
    }
    for (const char* foot : feet) {
      // on the ground: the capture's ankle within 1 cm of its height in the default pose
      if (std::abs(c.at(foot).y - captureRest.at(foot).y) > 0.01) continue;
      ++planted;
      const double d = std::abs(m.at(foot).y - modelRest.at(foot).y);
      worstFoot = std::max(worstFoot, d);
      EXPECT_LE(d, 0.02) << "frame " << f << " " << foot;
    }
  }
  EXPECT_GT(planted, 0);
  ::testing::Test::RecordProperty("worst_degrees", std::to_string(worstAngle));
  ::testing::Test::RecordProperty("worst_foot_metres", std::to_string(worstFoot));
}

}  // namespace

TEST(Bvh2hanimRetarget, HandMadeTPoseCaptureOnEachSampleHumanoid) {
  // a T-pose capture (arms along X) whose legs and arms swing, onto the I-pose samples
  TestFigureOptions o;
  o.frames = 21;
  o.amplitude = 12.0;
  TempDir dir;
  std::string text = testFigureBvh(o);
  writeText(dir.file("swing.bvh"), text);
  for (const char* model : {"Mira", "Tomas"}) checkRetarget(dir.file("swing.bvh"), "swing", model);
}

TEST(Bvh2hanimRetarget, CmuCaptureOnEachSampleHumanoid) {
  const std::string in = corpusFile("bvh/ad_cmu1_jumping_jacks.bvh");
  if (in.empty()) GTEST_SKIP() << "corpus not available";
  for (const char* model : {"Mira", "Tomas"}) checkRetarget(in, "ad_cmu1_jumping_jacks", model);
}

TEST(Bvh2hanimRetarget, ZUpMixamoNamedCaptureOnEachSampleHumanoid) {
  const std::string in = corpusFile("bvh/ad_fair1_dab.bvh");
  if (in.empty()) GTEST_SKIP() << "corpus not available";
  for (const char* model : {"Mira", "Tomas"}) checkRetarget(in, "ad_fair1_dab", model);
}

TEST(Bvh2hanimRetarget, ClipsOnlyWritesTheMotionWithoutShapesAndReportsTheModel) {
  TempDir dir;
  TestFigureOptions o;
  writeText(dir.file("fig.bvh"), testFigureBvh(o));
  const RunResult r = run({kBvh2hanim, dir.file("fig.bvh"), "-o", dir.path(), "--model", kSamples + "Tomas.x3d",
                           "--clips-only", "--report", "json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json f = nlohmann::json::parse(r.out)["files"][0];
  EXPECT_EQ(f["model"], kSamples + "Tomas.x3d");
  // Tomas (LOA 1) has no clavicles: the capture's are dropped; sacroiliac is not in the capture
  const std::vector<std::string> dropped = f["dropped"], untouched = f["untouched"];
  EXPECT_NE(std::find(dropped.begin(), dropped.end(), "l_sternoclavicular"), dropped.end());
  EXPECT_NE(std::find(untouched.begin(), untouched.end(), "sacroiliac"), untouched.end());
  // the note is at the BVH joint (LeftCollar: line 24, after Head's End Site and two closing braces)
  EXPECT_NE(r.err.find("fig.bvh:24:3: note: the model has no joint 'l_sternoclavicular': its motion is dropped "
                       "[bvh.retarget]"),
            std::string::npos)
      << r.err;
  // the legs: Tomas's hip-knee-ankle over the figure's 82 cm
  EXPECT_GT(f["translationScale"].get<double>(), 0.5);
  const std::string x3d = readText(dir.file("fig.x3d"));
  EXPECT_EQ(x3d.find("<Shape>"), std::string::npos);
  EXPECT_NE(x3d.find("<TimeSensor DEF='fig'"), std::string::npos);
  EXPECT_NE(x3d.find("name='sacroiliac'"), std::string::npos);  // the model's joint
  EXPECT_EQ(run({kValidate, dir.file("fig.x3d")}).exitCode, 0);
  // a model that is not a humanoid file
  writeText(dir.file("m.obj"), "v 0 0 0\n");
  const RunResult bad = run({kBvh2hanim, dir.file("fig.bvh"), "-o", dir.file("bad"), "--model", dir.file("m.obj")});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("[model.form]"), std::string::npos) << bad.err;
}
