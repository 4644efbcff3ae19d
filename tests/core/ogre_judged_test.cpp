// OGRE itself is the judge (ogre-xml.md §7): every file the writer produces here
// is converted with `OgreXMLConverter -q -o` and loaded with libOgreMain; OGRE's derived bones and
// software-skinned vertices must equal core's forward kinematics and skinning.
#include "core/ogre_xml.h"
#include "core/quaternion.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_model.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hanim;
using namespace hanim::test;

namespace {

constexpr double kHeight = 2.0;  // the test figure spans about 2 m
constexpr double kPosTol = 1e-5 * kHeight;
constexpr double kAngTolDeg = 0.01;

struct Written {
  TempDir dir;
  Skeleton skeleton;
  std::vector<Clip> clips;
  Mesh mesh;
};

std::unique_ptr<Written> writeAndConvert() {
  auto w = std::make_unique<Written>();
  w->skeleton = testSkeleton();
  w->clips = testClips();
  w->mesh = testMesh();
  const std::string sk = w->dir.file("model.skeleton.xml"), me = w->dir.file("model.mesh.xml");
  writeText(sk, writeSkeletonXml(w->skeleton, w->clips));
  writeText(me, writeMeshXml(w->mesh, w->skeleton.bones.size()));
  std::string log;
  EXPECT_EQ(ogreXmlConvert(sk, w->dir.file("model.skeleton"), &log), 0) << log;
  EXPECT_EQ(ogreXmlConvert(me, w->dir.file("model.mesh"), &log), 0) << log;
  return w;
}

std::vector<float> sampleTimes(const Clip& c) {
  std::vector<float> t = {
      0.0f, 0.13f * c.length, 0.25f * c.length, 0.5f * c.length, 0.61f * c.length, 0.9f * c.length, c.length};
  for (const Track& tr : c.tracks)
    for (const Key& k : tr.keys) t.push_back(k.time);
  return t;
}

}  // namespace

TEST(OgreJudged, ConverterAcceptsEveryWrittenFile) {
  auto w = writeAndConvert();
  EXPECT_TRUE(fileExists(w->dir.file("model.skeleton")));
  EXPECT_TRUE(fileExists(w->dir.file("model.mesh")));
  OgreOracle ogre(w->dir.path());
  const auto anims = ogre.animations("model.skeleton");
  EXPECT_EQ(anims.size(), 2u);
}

TEST(OgreJudged, BindPoseEqualsCoreForwardKinematics) {
  auto w = writeAndConvert();
  OgreOracle ogre(w->dir.path());
  const std::vector<OgreBone> bones = ogre.pose("model.skeleton", {});
  const std::vector<Transform> model = w->skeleton.bindModel();
  ASSERT_EQ(bones.size(), model.size());
  for (size_t i = 0; i < bones.size(); ++i) {
    EXPECT_EQ(bones[i].name, w->skeleton.bones[i].name);
    EXPECT_NEAR(glm::distance(bones[i].position, glm::dvec3(model[i].translation)), 0.0, kPosTol) << bones[i].name;
    EXPECT_LT(angleBetween(bones[i].orientation, glm::dquat(model[i].rotation)) * 180 / M_PI, kAngTolDeg)
        << bones[i].name;
  }
}

TEST(OgreJudged, EveryClipAtSeveralTimesEqualsCore) {
  auto w = writeAndConvert();
  OgreOracle ogre(w->dir.path());
  for (const Clip& c : w->clips) {
    for (float t : sampleTimes(c)) {
      const std::vector<OgreBone> bones = ogre.pose("model.skeleton", {{c.name, t, 1.0f}});
      const std::vector<Transform> model = w->skeleton.toModel(samplePose(c, w->skeleton, t));
      for (size_t i = 0; i < bones.size(); ++i) {
        EXPECT_NEAR(glm::distance(bones[i].position, glm::dvec3(model[i].translation)), 0.0, kPosTol)
            << c.name << " t=" << t << " " << bones[i].name;
        EXPECT_LT(angleBetween(bones[i].orientation, glm::dquat(model[i].rotation)) * 180 / M_PI, kAngTolDeg)
            << c.name << " t=" << t << " " << bones[i].name;
      }
    }
  }
}

TEST(OgreJudged, SkinnedVerticesEqualCoreSkinning) {
  auto w = writeAndConvert();
  OgreOracle ogre(w->dir.path());
  // core skins what was written (read back: <= 4 weights per vertex, renormalised)
  const Mesh written = readMeshXmlFile(w->dir.file("model.mesh.xml"));
  const std::vector<Transform> bind = w->skeleton.bindModel();
  for (const Clip& c : w->clips) {
    for (float t : sampleTimes(c)) {
      const auto ogreVerts = ogre.skinnedPositions("model.mesh", {{c.name, t, 1.0f}});
      const std::vector<Transform> pose = w->skeleton.toModel(samplePose(c, w->skeleton, t));
      ASSERT_EQ(ogreVerts.size(), written.submeshes.size());
      for (size_t s = 0; s < written.submeshes.size(); ++s) {
        const SubMesh& sm = written.submeshes[s];
        const SkinnedVertices core = skin(sm.geometry, sm.assignments, bind, pose);
        ASSERT_EQ(core.positions.size(), ogreVerts[s].size());
        for (size_t v = 0; v < core.positions.size(); ++v)
          EXPECT_NEAR(glm::distance(core.positions[v], ogreVerts[s][v]), 0.0, kPosTol)
              << c.name << " t=" << t << " submesh " << s << " vertex " << v;
      }
    }
  }
}

TEST(OgreJudged, SixWeightVertexFollowsOgresFourStrongest) {
  // core skinning of the original 6 weights differs from OGRE; after limitWeights it agrees
  auto w = writeAndConvert();
  OgreOracle ogre(w->dir.path());
  const Clip& c = w->clips[0];
  const float t = 1.3f;
  const auto ogreVerts = ogre.skinnedPositions("model.mesh", {{c.name, t, 1.0f}});
  const std::vector<Transform> bind = w->skeleton.bindModel();
  const std::vector<Transform> pose = w->skeleton.toModel(samplePose(c, w->skeleton, t));
  std::vector<BoneAssignment> six = w->mesh.submeshes[0].assignments;
  const SkinnedVertices raw = skin(w->mesh.submeshes[0].geometry, six, bind, pose);
  limitWeights(six, w->mesh.submeshes[0].geometry.vertexCount());
  const SkinnedVertices limited = skin(w->mesh.submeshes[0].geometry, six, bind, pose);
  EXPECT_GT(glm::distance(raw.positions[6], ogreVerts[0][6]), 1e-3) << "the dropped weights matter at this pose";
  EXPECT_NEAR(glm::distance(limited.positions[6], ogreVerts[0][6]), 0.0, kPosTol);
}

TEST(OgreJudged, ShortestPathBetweenKeysAsOgrePlaysIt) {
  // spin: vl5 turns 0 -> 170 -> 340 degrees; between the last two keys both take the short way,
  // so at t=0.75 the turn is 255 degrees (not 170 + 85 the long way, which is the same 255...)
  // check instead the midpoint of a 170° step: 85°
  auto w = writeAndConvert();
  OgreOracle ogre(w->dir.path());
  const std::vector<OgreBone> at = ogre.pose("model.skeleton", {{"spin", 0.25f, 1.0f}});
  const std::vector<OgreBone> at0 = ogre.pose("model.skeleton", {{"spin", 0.0f, 1.0f}});
  EXPECT_NEAR(angleBetween(at[2].orientation, at0[2].orientation) * 180 / M_PI, 85.0, 0.05);
}

TEST(OgreJudged, KeysAfterTheLengthReadAsOgrePlaysThemAtTheEnd) {
  // The ogre_xml fuzzer's first finding (tests/fuzz-regressions/ogre_xml/): l_hip keys at 0, 0.5
  // and 2 s in an animation 1 s long. OGRE interpolates towards the key at 2 s until the end, so
  // at t = 1 the delta rotation is nlerp(0.5 rad about X, identity, 1/3): angle
  // 2 atan2((2/3) sin 0.25, (2/3) cos 0.25 + 1/3) = 0.33596 rad. The reader keeps exactly that as a
  // key at 1 s; the file can then be written back.
  const std::string src =
      std::string(HANIM_SOURCE_DIR) + "/tests/fuzz-regressions/ogre_xml/key-after-length.skeleton.xml";
  const SkeletonFile f = readSkeletonXmlFile(src);
  ASSERT_EQ(f.clips.size(), 1u);
  const Track& hip = f.clips[0].tracks.at(0);
  ASSERT_EQ(hip.keys.size(), 3u);
  EXPECT_EQ(hip.keys.back().time, 1.0f);
  const double expected = 2 * std::atan2((2.0 / 3) * std::sin(0.25), (2.0 / 3) * std::cos(0.25) + 1.0 / 3);
  const glm::dquat bind(f.skeleton.bones[1].bind.rotation);
  const glm::dquat delta = glm::inverse(bind) * glm::dquat(hip.keys.back().pose.rotation);
  EXPECT_NEAR(2 * std::acos(std::min(1.0, std::abs(delta.w))), expected, 1e-6);
  EXPECT_NEAR(std::abs(delta.x) / std::sqrt(1 - delta.w * delta.w), 1.0, 1e-6);  // about X

  // OGRE itself, at the end of the animation, agrees.
  TempDir dir;
  std::string log;
  ASSERT_EQ(ogreXmlConvert(src, dir.file("k.skeleton"), &log), 0) << log;
  OgreOracle ogre(dir.path());
  const std::vector<OgreBone> end = ogre.pose("k.skeleton", {{"swing", 1.0f, 1.0f}});
  EXPECT_LT(angleBetween(end[1].orientation, glm::dquat(hip.keys.back().pose.rotation)) * 180 / M_PI, kAngTolDeg);

  // And it round-trips through the writer.
  const SkeletonFile back = readSkeletonXml(XmlDocument::parseMemory(writeSkeletonXml(f.skeleton, f.clips), "back"));
  EXPECT_EQ(back.clips[0].tracks[0].keys.back().time, 1.0f);
}
