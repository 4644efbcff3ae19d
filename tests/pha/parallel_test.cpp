// §9 parallel branches: joint masks (a joint and everything below it), the overlap rule, holding
// the last pose in a shorter branch, per-branch transitions.
#include "pha/parallel.h"

#include "pha/blender.h"
#include "tests/pha/blend_support/blend_fixtures.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::blendtest;

namespace {

Clip constant(const char* name, std::vector<std::pair<const char*, double>> bones, float length = 1.0f) {
  Clip c;
  c.name = name;
  c.length = length;
  for (auto [b, d] : bones) c.tracks.push_back(rotXTrack(b, {{0.0f, d}, {length, d}}));
  return c;
}

TEST(Parallel, JointMaskIsSubtree) {
  const Skeleton s = smallSkeleton();
  const SkeletonLayout layout(s);
  std::vector<std::string> missing;
  const std::vector<uint8_t> m = jointMask(s, layout, {"l_hip", "r_shoulder", "x_wing"}, &missing);
  std::vector<std::string> in;
  for (size_t i = 0; i < m.size(); ++i)
    if (m[i]) in.push_back(s.bones[i].name);
  EXPECT_EQ(in, (std::vector<std::string>{"l_hip", "l_knee", "r_shoulder", "r_elbow"}));
  EXPECT_EQ(missing, std::vector<std::string>{"x_wing"});
  EXPECT_EQ(jointMask(s, layout, {}).size(), s.bones.size());
}

// Legs + arms for 1 s: the legs branch (joints l_hip r_hip) plays a clip that also moves
// l_shoulder and skullbase; the arms branch (l_shoulder r_shoulder) plays a 0.5 s clip that also
// moves l_hip. Each branch only drives its joints; skullbase (in neither) keeps the bind pose; the
// arms branch holds its last pose after 0.5 s (no `duration`, §9).
TEST(Parallel, LegsAndArmsWithMasks) {
  TimelineBuilder b;
  const uint32_t legs =
      b.clip(constant("legs", {{"l_hip", 30.0}, {"l_knee", 40.0}, {"l_shoulder", 77.0}, {"skullbase", 50.0}}));
  const uint32_t arms = b.clip(constant("arms", {{"l_shoulder", 60.0}, {"l_elbow", 20.0}, {"l_hip", 99.0}}, 0.5f));
  b.parallel(1.0);
  const uint32_t lLegs = b.branch({"l_hip", "r_hip"});
  const uint32_t lArms = b.branch({"l_shoulder", "r_shoulder"});
  b.play(legs, 1.0, std::nullopt, lLegs);
  b.play(arms, 0.5, std::nullopt, lArms);
  b.endParallel();
  const Timeline tl = b.build();
  const Skeleton s = smallSkeleton();
  Blender p(tl, s);
  Pose pose;
  auto at = [&](const char* bone) { return angleDeg(pose[size_t(s.find(bone))].rotation); };
  for (double t : {0.25, 0.75}) {
    p.pose(t, pose);
    SCOPED_TRACE(t);
    EXPECT_NEAR(at("l_hip"), 30.0, 1e-3);
    EXPECT_NEAR(at("l_knee"), 40.0, 1e-3);
    EXPECT_NEAR(at("l_shoulder"), 60.0, 1e-3);  // the arms branch, not the legs clip's 77
    EXPECT_NEAR(at("l_elbow"), 20.0, 1e-3);     // below l_shoulder, held after 0.5 s
    EXPECT_NEAR(at("skullbase"), 0.0, 1e-3);    // in no branch: bind pose
  }
}

// Overlap (§9): a third branch on l_elbow wins over the arms branch (later wins); with weight 0.5
// it blends: (20 + 80) / 2 = 50 deg (same axis, SLERP exact; NLERP too at w = 1/2).
TEST(Parallel, LaterBranchWinsUnlessWeighted) {
  for (double weight : {-1.0, 0.5}) {
    TimelineBuilder b;
    const uint32_t arms = b.clip(constant("arms", {{"l_shoulder", 60.0}, {"l_elbow", 20.0}}));
    const uint32_t elbow = b.clip(constant("elbow", {{"l_elbow", 80.0}}));
    b.parallel(1.0);
    const uint32_t l1 = b.branch({"l_shoulder"});
    const uint32_t l2 = b.branch({"l_elbow"}, weight);
    b.play(arms, 1.0, std::nullopt, l1);
    b.play(elbow, 1.0, std::nullopt, l2);
    b.endParallel();
    const Timeline tl = b.build();
    const Skeleton s = smallSkeleton();
    Blender p(tl, s);
    Pose pose;
    p.pose(0.5, pose);
    EXPECT_NEAR(angleDeg(pose[size_t(s.find("l_elbow"))].rotation), weight < 0 ? 80.0 : 50.0, 1e-3);
    EXPECT_NEAR(angleDeg(pose[size_t(s.find("l_shoulder"))].rotation), 60.0, 1e-3);
  }
}

// Transitions are generated per branch (§9): a stand clip (l_hip 0, l_shoulder 0) then the
// parallel, each edge given 0.4 s. Mode 2: both branches blend over [0.8, 1.2] from the stand's
// last pose; at the joint (t = 1) each shows its transition midpoint: l_hip 15 deg (0 -> 30),
// l_shoulder 30 deg (0 -> 60).
TEST(Parallel, PerBranchTransitions) {
  TimelineBuilder b;
  const uint32_t stand = b.clip(constant("stand", {{"l_hip", 0.0}, {"l_shoulder", 0.0}}));
  const uint32_t legs = b.clip(constant("legs", {{"l_hip", 30.0}}));
  const uint32_t arms = b.clip(constant("arms", {{"l_shoulder", 60.0}}));
  b.play(stand, 1.0, 0.4);
  b.parallel(1.0);
  const uint32_t lLegs = b.branch({"l_hip"});
  const uint32_t lArms = b.branch({"l_shoulder"});
  b.play(legs, 1.0, std::nullopt, lLegs);
  b.play(arms, 1.0, std::nullopt, lArms);
  b.endParallel();
  const Timeline tl = b.build();
  const Skeleton s = smallSkeleton();
  BlendSettings st;
  st.interpolation.rotation = RotationInterpolation::Slerp;
  Blender p(tl, s, st);
  int branchEdges = 0;
  for (const TransitionInfo& t : p.transitions())
    if (t.lane > 0 && t.from == 0) {
      ++branchEdges;
      EXPECT_NEAR(t.begin, 0.8, 1e-9);
      EXPECT_NEAR(t.end, 1.2, 1e-9);
    }
  EXPECT_EQ(branchEdges, 2);
  Pose pose;
  p.pose(1.0, pose);
  EXPECT_NEAR(angleDeg(pose[size_t(s.find("l_hip"))].rotation), 15.0, 1e-3);
  EXPECT_NEAR(angleDeg(pose[size_t(s.find("l_shoulder"))].rotation), 30.0, 1e-3);
  p.pose(0.5, pose);
  EXPECT_NEAR(angleDeg(pose[size_t(s.find("l_hip"))].rotation), 0.0, 1e-3);
  p.pose(1.5, pose);
  EXPECT_NEAR(angleDeg(pose[size_t(s.find("l_hip"))].rotation), 30.0, 1e-3);
  EXPECT_NEAR(angleDeg(pose[size_t(s.find("l_shoulder"))].rotation), 60.0, 1e-3);
}

}  // namespace
