// §8 root motion: five repeats walk five strides; a 90 deg turn turns every later step; D7.1.
#include "pha/root_motion.h"

#include "pha/blender.h"
#include "tests/pha/blend_support/blend_fixtures.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::blendtest;

namespace {

// A stride: the root moves 0 -> 0.35 -> 0.7 m along +Z over 1 s, bobbing 0.9 -> 0.88 -> 0.9 m.
Clip walk() {
  Clip c;
  c.name = "walk";
  c.length = 1.0f;
  Track t;
  t.bone = "humanoid_root";
  for (auto [time, z, y] :
       std::vector<std::tuple<float, float, float>>{{0.0f, 0.0f, 0.9f}, {0.5f, 0.35f, 0.88f}, {1.0f, 0.7f, 0.9f}}) {
    Key k;
    k.time = time;
    k.pose.translation = glm::vec3(0.0f, y, z);
    t.keys.push_back(k);
  }
  c.tracks.push_back(t);
  return c;
}

// turn_left: the root turns 0 -> 90 deg about +Y in place (R3.1: +X is the figure's left, so a
// left turn takes +Z to +X).
Clip turnLeft() {
  Clip c;
  c.name = "turn_left";
  c.length = 1.0f;
  Track t;
  t.bone = "humanoid_root";
  for (auto [time, a] : std::vector<std::pair<float, double>>{{0.0f, 0.0}, {0.5f, 45.0}, {1.0f, 90.0}}) {
    Key k;
    k.time = time;
    k.pose.translation = glm::vec3(0.0f, 0.9f, 0.0f);
    k.pose.rotation = rotY(a);
    t.keys.push_back(k);
  }
  c.tracks.push_back(t);
  return c;
}

glm::vec3 rootAt(Blender& p, double t) {
  Pose pose;
  p.pose(t, pose);
  return pose[size_t(p.rootBone())].translation;
}

// Five repeats: stride k (0-based) runs from z = 0.7k; at t = k + 0.5 the root is at 0.35 + 0.7k
// and at the end at 5 * 0.7 = 3.5 m. Height stays absolute (0.88 mid-stride). With
// rootMotion="absolute" every repeat jumps back: z = 0.35 at t = 3.5.
TEST(RootMotion, FiveRepeatsWalkFiveStrides) {
  TimelineBuilder b;
  const uint32_t w = b.clip(walk());
  for (int i = 0; i < 5; ++i) b.play(w, 1.0);
  const Timeline tl = b.build();
  Blender p(tl, smallSkeleton());
  for (int k = 0; k < 5; ++k) {
    const glm::vec3 r = rootAt(p, k + 0.5);
    EXPECT_NEAR(r.z, 0.35 + 0.7 * k, 1e-5) << k;
    EXPECT_NEAR(r.x, 0.0, 1e-6);
    EXPECT_NEAR(r.y, 0.88, 1e-6);
  }
  EXPECT_NEAR(rootAt(p, 5.0).z, 3.5, 1e-5);
  // Root motion leaves no pose gap at the repeats: the automatic transitions are 0 (D7.1).
  for (const TransitionInfo& t : p.transitions()) EXPECT_EQ(t.seconds, 0.0);
  BlendSettings abs;
  abs.rootMotion = RootMotion::Absolute;
  Blender a(tl, smallSkeleton(), abs);
  EXPECT_NEAR(rootAt(a, 3.5).z, 0.35, 1e-5);
}

// turn_left then two strides: after the turn the heading is 90 deg, so each stride goes along +X:
// at t = 1.5 the root is at x = 0.35, z = 0; at t = 3, x = 1.4. The root's own orientation is
// turned too (the walk clip's identity becomes 90 deg about Y).
TEST(RootMotion, TurnChangesEveryLaterStep) {
  TimelineBuilder b;
  const uint32_t t = b.clip(turnLeft()), w = b.clip(walk());
  b.play(t, 1.0);
  b.play(w, 1.0);
  b.play(w, 1.0);
  const Timeline tl = b.build();
  Blender p(tl, smallSkeleton());
  glm::vec3 r = rootAt(p, 1.5);
  EXPECT_NEAR(r.x, 0.35, 1e-5);
  EXPECT_NEAR(r.z, 0.0, 1e-5);
  r = rootAt(p, 3.0);
  EXPECT_NEAR(r.x, 1.4, 1e-5);
  EXPECT_NEAR(r.z, 0.0, 1e-5);
  Pose pose;
  p.pose(2.5, pose);
  EXPECT_NEAR(deg(headingOf(pose[size_t(p.rootBone())].rotation)), 90.0, 1e-3);
  // D7.1: measured after root motion, the turn -> walk joint has no gap at the root (length 0);
  // without root motion the root would jump back 90 deg, a 90 deg gap.
  EXPECT_NEAR(deg(p.transitions()[0].autoLength.meanGap), 0.0, 1e-3);
  BlendSettings abs;
  abs.rootMotion = RootMotion::Absolute;
  Blender a(tl, smallSkeleton(), abs);
  EXPECT_NEAR(deg(a.transitions()[0].autoLength.meanGap), 90.0, 1e-3);
}

TEST(RootMotion, YawAndHeading) {
  EXPECT_NEAR(deg(headingOf(rotY(30.0))), 30.0, 1e-4);
  EXPECT_NEAR(deg(headingOf(rotY(-120.0))), -120.0, 1e-4);
  // Pitch does not change the heading: 30 deg yaw then 40 deg pitch about the turned X.
  EXPECT_NEAR(deg(headingOf(rotY(30.0) * rotX(40.0))), 30.0, 1e-4);
  // accumulateRootMotion directly: a clip ending 1 m ahead turned 90 deg, then a clip that starts
  // at (5, 0.9, 5) facing 90 deg: its frame moves it to (0, *, 1) and turns it by 90 - 90 = 0.
  RootEnds a, c;
  a.first.translation = glm::vec3(0.0f, 0.9f, 0.0f);
  a.last.translation = glm::vec3(0.0f, 0.9f, 1.0f);
  a.last.rotation = rotY(90.0);
  c.first.translation = glm::vec3(5.0f, 0.9f, 5.0f);
  c.first.rotation = rotY(90.0);
  c.last = c.first;
  c.last.translation = glm::vec3(5.0f, 0.9f, 6.0f);  // moves +Z in its own frame
  const std::vector<RootFrame> f = accumulateRootMotion({a, c}, RootMotion::Accumulate);
  const Transform end = f[1].apply(c.last);
  EXPECT_NEAR(end.translation.x, 0.0, 1e-5);
  EXPECT_NEAR(end.translation.z, 2.0, 1e-5);
  EXPECT_NEAR(end.translation.y, 0.9, 1e-6);
}

}  // namespace
