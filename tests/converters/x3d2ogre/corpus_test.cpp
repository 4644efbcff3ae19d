// Every humanoid of ../shared/corpus/x3d converts with the real x3d2ogre program; OgreXMLConverter
// accepts every output; OGRE itself (libOgreMain) poses the converted skeleton for each clip at 7
// times and its model-space joint positions must equal an independent X3D evaluator
// (tests/converters/support/x3d_evaluator.h, no converter code) within 1e-4 of the humanoid's
// height; for the skinned files the OGRE-skinned vertices must equal X3D skinning likewise.
#include "core/ogre_xml.h"
#include "tests/converters/support/x3d_evaluator.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace hanim;
using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";

struct CorpusCase {
  const char* file;
  bool skinned;
};

const CorpusCase kCases[] = {
    {"BoxMan", true},
    {"DiamondManLOA0", false},
    {"DiamondManLOA1", false},
    {"HAnim1SpecificationLOA3Animation", false},
    {"HAnim2SpecificationLOA3Invisible", false},
    {"HAnimModelHandRight", false},
    {"JinLOA4", false},
    {"JoeHAnimKick1a", true},
    {"JoeKick", true},
    {"JohnJoint", false},
    {"KoreanCharacter09Ru", false},
    {"KoreanCharacterMotionAnnexD01Jin", false},
    {"WinterAndSpringTest", false},
};

std::vector<double> times(double length) {
  std::vector<double> t;
  for (double f : {0.0, 0.13, 0.37, 0.5, 0.71, 0.93, 1.0}) t.push_back(f * length);
  return t;
}

class Corpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(Corpus, ConvertsAndOgreAgreesWithTheIndependentEvaluator) {
  const CorpusCase c = GetParam();
  const std::string input = corpusFile(std::string("x3d/") + c.file + ".x3d");
  if (input.empty()) GTEST_SKIP() << "corpus not available";
  TempDir dir;
  RunResult r = run({kTool, input, "-o", dir.path()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string sk = dir.file(std::string(c.file) + ".skeleton.xml"),
                    me = dir.file(std::string(c.file) + ".mesh.xml");
  std::string log;
  ASSERT_EQ(ogreXmlConvert(sk, dir.file(std::string(c.file) + ".skeleton"), &log), 0) << log;
  const bool hasMesh = fileExists(me);
  if (hasMesh) {
    ASSERT_EQ(ogreXmlConvert(me, dir.file(std::string(c.file) + ".mesh"), &log), 0) << log;
  }
  if (c.skinned) {
    ASSERT_TRUE(hasMesh);
  }

  X3dEvaluator x3d(input);
  // The humanoid's height: the extent of its joints and skin; files whose joints do not span the
  // body (LOA0, or joints without centres) are measured against a nominal 1 m so the tolerance
  // does not collapse to nothing.
  const double height = std::max(x3d.height(), 1.0);
  const double tol = 1e-4 * height;
  OgreOracle ogre(dir.path());
  const std::string skeleton = std::string(c.file) + ".skeleton";
  const auto anims = ogre.animations(skeleton);

  // Bind/default pose with no animation: joints are where the file's default pose puts them,
  // except for skinned files, whose OGRE bind pose is the skin's binding pose (BASIC).
  std::vector<OgreBone> rest = ogre.pose(skeleton, {});
  ASSERT_EQ(rest.size(), x3d.joints().size());
  if (!c.skinned) {
    auto expect = x3d.jointPositions(-1, 0);
    for (size_t j = 0; j < rest.size(); ++j)
      EXPECT_NEAR(glm::length(rest[j].position - expect[j]), 0.0, tol) << c.file << " joint " << x3d.joints()[j].name;
  }
  size_t checkedClips = 0;
  for (size_t ci = 0; ci < x3d.clips().size(); ++ci) {
    const auto& clip = x3d.clips()[ci];
    ASSERT_NE(std::find(anims.begin(), anims.end(), clip.name), anims.end())
        << c.file << ": no OGRE animation named " << clip.name;
    ++checkedClips;
    for (double t : times(clip.length)) {
      auto bones = ogre.pose(skeleton, {{clip.name, float(t), 1.0f}});
      auto expect = x3d.jointPositions(int(ci), t);
      // Report the first joint (in skeleton order: ancestors first) that is off, the source of the error.
      double worst = 0;
      int firstBad = -1;
      for (size_t j = 0; j < bones.size(); ++j) {
        const double e = glm::length(bones[j].position - expect[j]);
        worst = std::max(worst, e);
        if (e > tol && firstBad < 0) firstBad = int(j);
      }
      EXPECT_LE(worst, tol) << c.file << " clip " << clip.name << " t=" << t << " first joint off: "
                            << (firstBad >= 0 ? x3d.joints()[size_t(firstBad)].name : std::string());
    }
  }
  if (c.skinned) {
    // Skinned files are bound in the binding pose; the animation default_pose shows the file's
    // default pose (one key: the same at any time).
    ASSERT_NE(std::find(anims.begin(), anims.end(), "default_pose"), anims.end()) << c.file;
    ++checkedClips;
    const auto expect = x3d.jointPositions(-1, 0);
    for (float t : {0.0f, 0.7f}) {
      const auto bones = ogre.pose(skeleton, {{"default_pose", t, 1.0f}});
      for (size_t j = 0; j < bones.size(); ++j)
        EXPECT_NEAR(glm::length(bones[j].position - expect[j]), 0.0, tol)
            << c.file << " default_pose joint " << x3d.joints()[j].name;
    }
  }
  EXPECT_EQ(checkedClips, anims.size()) << "OGRE has clips the evaluator does not know";

  if (!c.skinned) return;
  // Skinned vertices: match each OGRE vertex to its skinCoord point by bind position; compare the
  // vertices whose X3D weights OGRE can represent exactly (<= 4 joints, summing to 1).
  Mesh mesh = readMeshXmlFile(me);
  const auto skinRest = x3d.skinRest();
  const auto weights = x3d.skinWeights();
  std::vector<std::vector<int>> match;  // per submesh, per vertex: skin index or -1
  size_t comparable = 0;
  for (const SubMesh& sm : mesh.submeshes) {
    std::vector<int> m;
    for (const glm::vec3& p : mesh.geometryOf(sm).positions) {
      int found = -1, count = 0;
      for (size_t i = 0; i < skinRest.size(); ++i)
        if (glm::length(glm::dvec3(p) - skinRest[i]) < 1e-5) found = int(i), ++count;
      double sum = 0;
      if (found >= 0)
        for (auto& w : weights[size_t(found)]) sum += w.second;
      const bool ok = found >= 0 && count == 1 && !weights[size_t(found)].empty() &&
                      weights[size_t(found)].size() <= 4 && std::abs(sum - 1) < 1e-3;
      m.push_back(ok ? found : -1);
      comparable += ok;
    }
    match.push_back(m);
  }
  ASSERT_GT(comparable, skinRest.size() / 3) << c.file << ": too few comparable skin vertices";
  for (int ci = -1; ci < int(x3d.clips().size()); ++ci) {  // -1: the default pose
    const std::string name = ci < 0 ? "default_pose" : x3d.clips()[size_t(ci)].name;
    for (double t : ci < 0 ? std::vector<double>{0.0} : times(x3d.clips()[size_t(ci)].length)) {
      auto skinned = ogre.skinnedPositions(std::string(c.file) + ".mesh", {{name, float(t), 1.0f}});
      auto expect = x3d.skinPositions(ci, t);
      ASSERT_EQ(skinned.size(), match.size());
      double worst = 0;
      for (size_t s = 0; s < skinned.size(); ++s)
        for (size_t v = 0; v < skinned[s].size(); ++v)
          if (match[s][v] >= 0)
            worst = std::max(worst, glm::length(glm::dvec3(skinned[s][v]) - expect[size_t(match[s][v])]));
      EXPECT_LE(worst, tol) << c.file << " clip " << name << " t=" << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(X3d, Corpus, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.file); });

TEST(CorpusNoHumanoid, AnimationOnlyFileIsAnErrorSayingSo) {
  const std::string input = corpusFile("x3d/LOA1_WalkAnimation.x3d");
  if (input.empty()) GTEST_SKIP() << "corpus not available";
  TempDir dir;
  RunResult r = run({kTool, input, "-o", dir.path()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("no humanoid"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[humanoid.missing]"), std::string::npos) << r.err;
  EXPECT_TRUE(listDir(dir.path()).empty());
}

}  // namespace
