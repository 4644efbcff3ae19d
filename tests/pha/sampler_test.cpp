// The runtime sampler: R7.7 NLERP vs SLERP, R7.8 hemisphere continuity on load, cursors, spline.
#include "pha/sampler.h"

#include "tests/pha/blend_support/blend_fixtures.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::blendtest;

namespace {

Clip quarterTurn() {
  Clip c;
  c.name = "quarter";
  c.length = 1.0f;
  Track t;
  t.bone = "l_shoulder";
  Key a, b;
  a.time = 0.0f;
  b.time = 1.0f;
  b.pose.rotation = rotY(90.0);
  t.keys = {a, b};
  c.tracks.push_back(t);
  return c;
}

// R7.7: at 90 degrees and t = 0.25, SLERP turns 22.5 deg; NLERP normalises
// (0.75 + 0.25 cos45, 0.25 sin45) = (0.9267767, 0.1767767): 2 atan2(0.1767767, 0.9267767) = 21.60 deg.
TEST(Sampler, NlerpVsSlerpAt90DegreesR7_7) {
  const Skeleton s = smallSkeleton();
  const BoundClip c(quarterTurn(), s);
  Interpolation lerp, sph;
  sph.rotation = RotationInterpolation::Slerp;
  EXPECT_NEAR(angleDeg(c.sampleTrack(0, 0.25f, lerp).rotation), 21.60, 0.01);
  EXPECT_NEAR(angleDeg(c.sampleTrack(0, 0.25f, sph).rotation), 22.50, 0.001);
  // Both agree at the ends and the middle (45 deg).
  EXPECT_NEAR(angleDeg(c.sampleTrack(0, 0.5f, lerp).rotation), 45.0, 0.001);
  EXPECT_NEAR(angleDeg(c.sampleTrack(0, 0.5f, sph).rotation), 45.0, 0.001);
}

// R7.8: a key stored on the other hemisphere (-q) is flipped on load, and sampling between it
// and its neighbour turns the short way: keys 0, 80, 160 deg (the last stored as -q).
TEST(Sampler, FlippedKeyIsMadeContinuousR7_8) {
  Clip c;
  c.name = "flip";
  c.length = 2.0f;
  Track t = rotXTrack("l_elbow", {{0.0f, 0.0}, {1.0f, 80.0}, {2.0f, 160.0}});
  t.keys[2].pose.rotation = -t.keys[2].pose.rotation;
  c.tracks.push_back(t);
  BoundClip::BindReport report;
  const BoundClip b(c, smallSkeleton(), &report);
  EXPECT_EQ(report.flippedKeys, 1);
  EXPECT_GT(glm::dot(b.key(0, 1).rotation, b.key(0, 2).rotation), 0.0f);
  // Halfway between 80 and 160 deg is 120 deg, and the angular speed never exceeds the key speed
  // of 80 deg/s (+ NLERP's unevenness: at most 80 * 1.09 for an 80 deg interval).
  Interpolation in;
  in.rotation = RotationInterpolation::Slerp;
  EXPECT_NEAR(angleDeg(b.sampleTrack(0, 1.5f, in).rotation), 120.0, 0.01);
  glm::quat prev = b.sampleTrack(0, 0.0f, {}).rotation;
  for (int i = 1; i <= 200; ++i) {
    const glm::quat q = b.sampleTrack(0, i * 0.01f, {}).rotation;
    EXPECT_LT(gapDeg(prev, q) / 0.01, 80.0 * 1.1) << "at t=" << i * 0.01;
    prev = q;
  }
}

TEST(Sampler, CursorForwardBackwardAndRandomMatchCore) {
  Clip c;
  c.name = "many";
  c.length = 3.0f;
  std::vector<std::pair<float, double>> keys;
  for (int i = 0; i <= 30; ++i) keys.push_back({i * 0.1f, (i % 7) * 13.0});
  c.tracks.push_back(rotXTrack("l_knee", keys, glm::vec3(0.0f, -0.4f, 0.0f)));
  const BoundClip b(c, smallSkeleton());
  uint32_t cursor = 0;
  auto check = [&](float t) {
    const Transform ref = sampleTrack(c.tracks[0], t);  // core's independent binary-search sampler
    const Transform got = b.sampleTrack(0, t, {}, &cursor);
    EXPECT_LT(gapDeg(ref.rotation, got.rotation), 1e-3) << t;
    EXPECT_NEAR(glm::length(ref.translation - got.translation), 0.0, 1e-6);
  };
  for (int i = -5; i <= 320; ++i) check(i * 0.01f);                      // forward, past both ends
  for (int i = 320; i >= -5; --i) check(i * 0.01f);                      // backward
  for (int i = 0; i < 200; ++i) check(float((i * 7919) % 300) * 0.01f);  // random jumps
}

// Catmull-Rom on keys x = 0, 1, 4 at t = 0, 1, 2, sampled at t = 0.5: end tangent (1-0)/1 = 1,
// inner tangent (4-0)/2 = 2; Hermite at u = 1/2: 0*0.5 + 1*0.125 + 1*0.5 + 2*(-0.125) = 0.375
// (linear gives 0.5). Two-key tracks stay linear.
TEST(Sampler, CatmullRomTranslationR7_7) {
  Clip c;
  c.name = "move";
  c.length = 2.0f;
  Track t;
  t.bone = "humanoid_root";
  for (auto [time, x] : std::vector<std::pair<float, float>>{{0.0f, 0.0f}, {1.0f, 1.0f}, {2.0f, 4.0f}}) {
    Key k;
    k.time = time;
    k.pose.translation = glm::vec3(x, 0.9f, 0.0f);
    t.keys.push_back(k);
  }
  c.tracks.push_back(t);
  const BoundClip b(c, smallSkeleton());
  Interpolation spline;
  spline.translation = TranslationInterpolation::Spline;
  EXPECT_NEAR(b.sampleTrack(0, 0.5f, spline).translation.x, 0.375, 1e-6);
  EXPECT_NEAR(b.sampleTrack(0, 0.5f, {}).translation.x, 0.5, 1e-6);
  EXPECT_NEAR(b.sampleTrack(0, 1.0f, spline).translation.x, 1.0, 1e-6);  // passes through keys
  EXPECT_NEAR(b.sampleTrack(0, 0.5f, spline).translation.y, 0.9, 1e-6);
}

TEST(Sampler, BindsByBoneNameR11_1) {
  Clip c = quarterTurn();
  c.tracks.push_back(rotXTrack("x_tail", {{0.0f, 10.0}}));
  Track empty;
  empty.bone = "l_knee";
  c.tracks.push_back(empty);
  BoundClip::BindReport r;
  const Skeleton s = smallSkeleton();
  const BoundClip b(c, s, &r);
  ASSERT_EQ(b.trackCount(), 1u);
  EXPECT_EQ(b.trackBone(0), s.find("l_shoulder"));
  EXPECT_EQ(b.trackOf(s.find("l_knee")), -1);
  EXPECT_EQ(r.unknownBones, std::vector<std::string>{"x_tail"});
  EXPECT_EQ(r.emptyTracks, std::vector<std::string>{"l_knee"});
  // referenceSample() writes only animated bones.
  Pose p = s.bindLocal();
  p[size_t(s.find("l_knee"))].translation = glm::vec3(7.0f);
  SampleCursor cur = b.makeCursor();
  b.referenceSample(1.0f, {}, cur, p.data());
  EXPECT_EQ(p[size_t(s.find("l_knee"))].translation, glm::vec3(7.0f));
  EXPECT_NEAR(angleDeg(p[size_t(s.find("l_shoulder"))].rotation), 90.0, 1e-3);
  // sample() writes the whole SoA pose: the bind pose where the clip has no track.
  const SkeletonLayout layout(s);
  SoaPose soa;
  layout.toSoa(p.data(), soa);
  SoaCursor sc;
  b.sample(1.0f, {}, sc, soa);
  Pose q(s.bones.size());
  layout.fromSoa(soa, q.data());
  EXPECT_EQ(q[size_t(s.find("l_knee"))].translation, s.bones[size_t(s.find("l_knee"))].bind.translation);
  EXPECT_NEAR(angleDeg(q[size_t(s.find("l_shoulder"))].rotation), 90.0, 1e-3);
}

}  // namespace
