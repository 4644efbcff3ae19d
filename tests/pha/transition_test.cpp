// R7.2 transition segments and R7.3 automatic length (D7.1-D7.4), R7.5 clamping.
#include "pha/transition.h"

#include "pha/blender.h"
#include "tests/pha/blend_support/blend_fixtures.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::blendtest;

namespace {

// Clip A: l_shoulder 0, 15, 30, 45, 60 deg about X at t = 0, .25, .5, .75, 1 (60 deg/s).
// Clip B: l_shoulder 100, 130, 160, 190 deg at t = 0, .25, .5, .75 (120 deg/s), length 0.75.
Clip clipA() {
  Clip c;
  c.name = "a";
  c.length = 1.0f;
  c.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 0.0}, {0.25f, 15.0}, {0.5f, 30.0}, {0.75f, 45.0}, {1.0f, 60.0}}));
  return c;
}
Clip clipB() {
  Clip c;
  c.name = "b";
  c.length = 0.75f;
  c.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 100.0}, {0.25f, 130.0}, {0.5f, 160.0}, {0.75f, 190.0}}));
  return c;
}

TransitionSegment segmentOf(const BoundClip& a, const BoundClip& b, const Skeleton& s, bool pairOnly = false) {
  Pose A = s.bindLocal(), B = s.bindLocal();
  for (size_t k = 0; k < a.trackCount(); ++k) A[size_t(a.trackBone(k))] = a.lastPose(k);
  for (size_t k = 0; k < b.trackCount(); ++k) B[size_t(b.trackBone(k))] = b.firstPose(k);
  return TransitionSegment::between(A, B, pairedBones(a, b, pairOnly));
}

// One paired bone: delta = 100 - 60 = 40 deg; vA = 45 deg / 0.75 s = 60 deg/s (last three
// intervals); vB = 90 deg / 0.75 s = 120 deg/s (first three); T = 40 / ((60 + 120) / 2) = 0.4444 s.
TEST(AutoLength, TwoClipsWithKnownSpeedsR7_3) {
  const Skeleton s = smallSkeleton();
  const BoundClip a(clipA(), s), b(clipB(), s);
  const AutoLength r = automaticLength(segmentOf(a, b, s), a, 1.0, b, 1.0, {});
  EXPECT_NEAR(deg(r.meanGap), 40.0, 1e-3);
  EXPECT_NEAR(deg(r.speedFirst), 60.0, 1e-3);
  EXPECT_NEAR(deg(r.speedSecond), 120.0, 1e-3);
  EXPECT_NEAR(r.seconds, 40.0 / 90.0, 1e-5);
  EXPECT_FALSE(r.floorUsed);
  // Played twice as fast (rate 2, R6.3), A's speed in playback time doubles: vA = 120,
  // T = 40 / ((120 + 120) / 2) = 0.3333 s.
  EXPECT_NEAR(automaticLength(segmentOf(a, b, s), a, 2.0, b, 1.0, {}).seconds, 40.0 / 120.0, 1e-5);
}

// D7.2: a bone tracked only in A (l_hip held at 20 deg) counts with the bind pose in B: gaps 40
// and 20 -> delta 30; speeds (60 + 0) / 2 = 30 and (120 + 0) / 2 = 60 -> T = 30 / 45 = 0.6667 s.
// With --pair-only the hip is not paired and T is the one-bone 0.4444 s.
TEST(AutoLength, UnpairedBoneEasesToBindD7_2) {
  const Skeleton s = smallSkeleton();
  Clip ca = clipA();
  ca.tracks.push_back(rotXTrack("l_hip", {{0.0f, 20.0}}));
  const BoundClip a(ca, s), b(clipB(), s);
  const TransitionSegment seg = segmentOf(a, b, s);
  ASSERT_EQ(seg.bones.size(), 2u);
  const AutoLength r = automaticLength(seg, a, 1.0, b, 1.0, {});
  EXPECT_NEAR(deg(r.meanGap), 30.0, 1e-3);
  EXPECT_NEAR(deg(r.maxGap), 40.0, 1e-3);
  EXPECT_NEAR(r.seconds, 30.0 / 45.0, 1e-5);
  const TransitionSegment only = segmentOf(a, b, s, true);
  ASSERT_EQ(only.bones.size(), 1u);
  EXPECT_NEAR(automaticLength(only, a, 1.0, b, 1.0, {}).seconds, 40.0 / 90.0, 1e-5);
  // The hip eases from 20 deg to the bind pose: 10 deg halfway.
  Pose p = s.bindLocal();
  seg.sample(0.5f, RotationInterpolation::Slerp, p.data());
  EXPECT_NEAR(angleDeg(p[size_t(s.find("l_hip"))].rotation), 10.0, 1e-3);
}

// R7.3 decisions: gap below 0.5 deg -> 0; mean speed below the 30 deg/s floor -> the floor.
TEST(AutoLength, HalfDegreeRuleAndSpeedFloorR7_3) {
  const Skeleton s = smallSkeleton();
  Clip slowA, slowB;
  slowA.name = "slowA";
  slowA.length = 1.0f;
  slowA.tracks.push_back(rotXTrack("l_elbow", {{0.0f, 0.0}, {1.0f, 10.0}}));  // 10 deg/s
  slowB.name = "slowB";
  slowB.length = 1.0f;
  slowB.tracks.push_back(rotXTrack("l_elbow", {{0.0f, 25.0}, {1.0f, 35.0}}));  // 10 deg/s
  const BoundClip a(slowA, s), b(slowB, s);
  // delta = 15 deg, mean speed 10 < 30 -> T = 15 / 30 = 0.5 s.
  AutoLength r = automaticLength(segmentOf(a, b, s), a, 1.0, b, 1.0, {});
  EXPECT_TRUE(r.floorUsed);
  EXPECT_NEAR(r.seconds, 0.5, 1e-5);
  TransitionSettings slow;
  slow.speedFloor = rad(5.0);  // a floor under the clips' own 10 deg/s: theirs is used
  EXPECT_NEAR(automaticLength(segmentOf(a, b, s), a, 1.0, b, 1.0, slow).seconds, 1.5, 1e-4);
  slowB.tracks[0] = rotXTrack("l_elbow", {{0.0f, 10.4}, {1.0f, 20.0}});  // gap 0.4 deg
  const BoundClip b2(slowB, s);
  r = automaticLength(segmentOf(a, b2, s), a, 1.0, b2, 1.0, {});
  EXPECT_TRUE(r.belowMinGap);
  EXPECT_EQ(r.seconds, 0.0);
}

// D7.3 with few keys, a step and D7.4's held end keys: a clip whose key range ends before its
// length still "ends" in its last key's pose.
TEST(AutoLength, TrackSpeedEdgesD7_3) {
  const Skeleton s = smallSkeleton();
  Clip c;
  c.name = "c";
  c.length = 2.0f;
  c.tracks.push_back(rotXTrack("l_knee", {{0.5f, 0.0}, {1.0f, 30.0}}));  // one interval: 60 deg/s
  const BoundClip b(c, s);
  EXPECT_NEAR(deg(trackSpeed(b, s.find("l_knee"), 1.0, true)), 60.0, 1e-3);
  EXPECT_NEAR(deg(trackSpeed(b, s.find("l_knee"), 0.5, false)), 30.0, 1e-3);  // slower playback
  EXPECT_EQ(trackSpeed(b, s.find("l_hip"), 1.0, true), 0.0);                  // no track
  EXPECT_NEAR(angleDeg(b.lastPose(0).rotation), 30.0, 1e-3);
  EXPECT_NEAR(angleDeg(b.firstPose(0).rotation), 0.0, 1e-3);
}

// R7.2: the second key is taken on the first's hemisphere, so the turn is the short one even when
// a clip stores its first key as -q (a 170 deg pose against 190 = -170 deg).
TEST(TransitionSegment, ShortestTurnR7_2) {
  const Skeleton s = smallSkeleton();
  Pose A = s.bindLocal(), B = s.bindLocal();
  const size_t e = size_t(s.find("l_elbow"));
  A[e].rotation = rotX(170.0);
  B[e].rotation = -rotX(190.0);
  const TransitionSegment seg = TransitionSegment::between(A, B, {int(e)});
  EXPECT_GE(glm::dot(seg.from[0].rotation, seg.to[0].rotation), 0.0f);
  Pose p = A;
  seg.sample(0.5f, RotationInterpolation::Slerp, p.data());
  EXPECT_NEAR(gapDeg(p[e].rotation, rotX(180.0)), 0.0, 1e-3);  // through 180, not back through 0
}

}  // namespace
