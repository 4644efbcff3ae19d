// The blender over a whole timeline: a 120 deg pose gap, playing backwards, without transitions,
// one low-level clip, and the lengths it writes back into the timeline.
#include "pha/blender.h"

#include "tests/pha/blend_support/blend_fixtures.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::blendtest;

namespace {

// l_shoulder swings 0 -> 30 deg about X over 2 s (15 deg/s) in clip a,
// and clip b starts at 150 deg and swings on to 180 (15 deg/s): the gap is 150 - 30 = 120 deg.
// Mean speed 15 < 30 deg/s floor -> T = 120 / 30 = 4 s, clamped (mode 2) to the shorter segment, 2 s: window [1, 3];
// the joint (t = 2) shows the midpoint 90 deg (D7.5).
struct Gap120 {
  Timeline tl;
  Skeleton s = smallSkeleton();
  size_t sh = size_t(s.find("l_shoulder"));
  Gap120() {
    TimelineBuilder b;
    Clip a, c;
    a.name = "low";
    a.length = 2.0f;
    a.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 0.0}, {1.0f, 15.0}, {2.0f, 30.0}}));
    c.name = "high";
    c.length = 2.0f;
    c.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 150.0}, {1.0f, 165.0}, {2.0f, 180.0}}));
    b.play(b.clip(a), 2.0);
    b.play(b.clip(c), 2.0);
    tl = b.build();
  }
};

TEST(Blender, PoseGapOf120DegreesIsBridgedSmoothly) {
  Gap120 f;
  Blender p(f.tl, f.s);
  ASSERT_EQ(p.transitions().size(), 1u);
  const TransitionInfo& t = p.transitions()[0];
  EXPECT_NEAR(deg(t.autoLength.meanGap), 120.0, 1e-3);
  EXPECT_TRUE(t.autoLength.floorUsed);
  EXPECT_NEAR(t.requested, 4.0, 1e-4);
  EXPECT_NEAR(t.seconds, 2.0, 1e-12);
  EXPECT_EQ(t.origin, TransitionOrigin::Auto);
  Pose pose;
  p.pose(2.0, pose);
  EXPECT_NEAR(angleDeg(pose[f.sh].rotation), 90.0, 0.01);
  // Sampled at 100 fps no frame turns the shoulder by more than 3 deg (at most about 1.1 deg with
  // cosine weights: 120 deg over 2 s, peak slope about pi/2 * 60 deg/s = 94 deg/s), and nothing
  // approaches a long-way turn.
  p.pose(0.0, pose);
  glm::quat prev = pose[f.sh].rotation;
  double maxStep = 0.0;
  for (int i = 1; i <= 400; ++i) {
    p.pose(i * 0.01, pose);
    maxStep = std::max(maxStep, gapDeg(prev, pose[f.sh].rotation));
    prev = pose[f.sh].rotation;
  }
  EXPECT_LT(maxStep, 3.0);
  EXPECT_GT(maxStep, 0.5);  // it does move
  // Without transitions the joint jumps by the whole 120 deg in one frame.
  BlendSettings off;
  off.transitions = false;
  Blender hard(f.tl, f.s, off);
  Pose a, b;
  hard.pose(1.999, a);
  hard.pose(2.0, b);
  EXPECT_NEAR(gapDeg(a[f.sh].rotation, b[f.sh].rotation), 120.0, 0.1);
}

TEST(Blender, BackwardsAndRandomAccessMatchForwards) {
  Gap120 f;
  Blender fwd(f.tl, f.s), other(f.tl, f.s);
  std::vector<Pose> forward;
  for (int i = 0; i <= 400; ++i) {
    Pose p;
    fwd.pose(i * 0.01, p);
    forward.push_back(p);
  }
  for (int i = 400; i >= 0; --i) {
    Pose p;
    other.pose(i * 0.01, p);
    for (size_t b = 0; b < p.size(); ++b) EXPECT_LT(gapDeg(p[b].rotation, forward[size_t(i)][b].rotation), 1e-4);
  }
  // Outside [0, duration] the ends hold.
  Pose early, late;
  other.pose(-5.0, early);
  other.pose(99.0, late);
  EXPECT_NEAR(angleDeg(early[f.sh].rotation), 0.0, 1e-3);
  EXPECT_NEAR(angleDeg(late[f.sh].rotation), 180.0, 1e-3);
}

TEST(Blender, SingleClipAndModelPose) {
  Gap120 f;
  Blender p(f.tl, f.s);
  Pose pose(p.boneCount());
  p.clipPose(1, 1.0, pose.data());
  EXPECT_NEAR(angleDeg(pose[f.sh].rotation), 165.0, 1e-3);
  // Model pose: keys are absolute local poses (core/clip.h) and these keys carry translation 0,
  // so the shoulder sits at root (0, 0.9, 0) + vl5 (0, 0.1, 0) = (0, 1.0, 0); the elbow's bind
  // offset (0, -0.3, 0) turned by R_x(90 deg) is (0, 0, -0.3): elbow at (0, 1.0, -0.3).
  std::vector<Transform> model(p.boneCount());
  p.modelPose(2.0, model.data());
  const glm::vec3 e = model[size_t(f.s.find("l_elbow"))].translation;
  EXPECT_NEAR(e.x, 0.0, 1e-5);
  EXPECT_NEAR(e.y, 1.0, 1e-5);
  EXPECT_NEAR(e.z, -0.3, 1e-4);
}

TEST(Blender, AnnotateFillsAutomaticSeconds) {
  Gap120 f;
  f.tl.tickLength = 0.5;  // seconds per tick: ticks = seconds / 0.5
  Blender p(f.tl, f.s);
  Timeline copy = f.tl;
  EXPECT_FALSE(copy.instances[0].transition.known);
  p.annotate(copy);
  EXPECT_TRUE(copy.instances[0].transition.known);
  EXPECT_EQ(copy.instances[0].transition.origin, TransitionOrigin::Auto);
  EXPECT_NEAR(copy.instances[0].transition.seconds, 2.0, 1e-12);
  EXPECT_NEAR(copy.instances[0].transition.ticks, 4.0, 1e-12);
  EXPECT_FALSE(copy.instances[1].hasTransition);
}

}  // namespace

namespace {

// What `pha timeline --json` needs: the automatic lengths written into the timeline, on a given
// model or on the first clip file's own skeleton.
TEST(Blender, FillTransitionLengthsForTimelineJson) {
  Gap120 f;
  Timeline tl = f.tl;
  const Diagnostics d = fillTransitionLengths(tl, &f.s);
  EXPECT_EQ(d.count(Severity::Warning), 0u);
  EXPECT_TRUE(tl.instances[0].transition.known);
  EXPECT_NEAR(tl.instances[0].transition.seconds, 2.0, 1e-12);
  Timeline own = f.tl;
  auto file = std::make_shared<SkeletonFile>(*own.files[0].data);
  file->skeleton = f.s;
  own.files[0].data = file;
  for (ClipRef& r : own.clips) r.clip = &file->clips[r.index];
  fillTransitionLengths(own);
  EXPECT_NEAR(own.instances[0].transition.seconds, 2.0, 1e-12);
}

}  // namespace
