// ProgramLanes (viewer/program_lanes.h), worked out by hand on a built timeline: the main
// sequence A (0-1 s), a parallel of 4 s (1-5 s) with branch 1 = B (1-2), C (2-3) that ends early
// and then holds C's end pose, and branch 2 = D (1-5); then E (5-6). No transitions, so the
// blender's times are the timeline's (R7.4 mode 2 does not move clips).
#include "viewer/program_lanes.h"

#include "tests/pha/blend_support/blend_fixtures.h"

#include <gtest/gtest.h>

namespace hanim::viewer {
namespace {

using hanim::blendtest::rotXTrack;
using hanim::blendtest::smallSkeleton;
using hanim::blendtest::TimelineBuilder;

Clip held(const char* name, const char* joint) {
  Clip c;
  c.name = name;
  c.length = 1.0f;
  c.tracks.push_back(rotXTrack(joint, {{0.0f, 0.0}, {1.0f, 10.0}}));
  return c;
}

TEST(ProgramLanes, BranchesPlayTogetherHoldWhenEndedAndTakeRowsOfTheirOwn) {
  TimelineBuilder b;
  const uint32_t a = b.play(b.clip(held("A", "l_shoulder")), 1.0, 0.0);
  b.parallel(4.0);
  const uint32_t l1 = b.branch({"l_shoulder"}), l2 = b.branch({"r_shoulder"});
  const uint32_t bb = b.play(b.clip(held("B", "l_shoulder")), 1.0, 0.0, l1);
  const uint32_t c = b.play(b.clip(held("C", "l_shoulder")), 1.0, 0.0, l1);
  const uint32_t d = b.play(b.clip(held("D", "r_shoulder")), 4.0, 0.0, l2);
  b.endParallel();
  const uint32_t e = b.play(b.clip(held("E", "l_shoulder")), 1.0, 0.0);
  const pha::Timeline tl = b.build();
  pha::BlendSettings settings;
  settings.transitions = false;
  const pha::Blender blender(tl, smallSkeleton(), settings);
  ASSERT_NEAR(blender.duration(), 6.0, 1e-9);
  const ProgramLanes lanes(tl, blender);

  EXPECT_NEAR(lanes.parallelStart(0), 1.0, 1e-9);
  EXPECT_NEAR(lanes.parallelEnd(0), 5.0, 1e-9);
  EXPECT_EQ(lanes.playingLanes(0.5), std::vector<uint32_t>{0});
  EXPECT_EQ(lanes.instanceAt(0, 0.5), a);
  EXPECT_EQ(lanes.playingLanes(1.5), (std::vector<uint32_t>{l1, l2}));
  EXPECT_EQ(lanes.instanceAt(l1, 1.5), bb);
  EXPECT_EQ(lanes.instanceAt(l2, 1.5), d);
  bool isHeld = true;
  EXPECT_EQ(lanes.instanceAt(l1, 2.5, &isHeld), c);
  EXPECT_FALSE(isHeld);
  EXPECT_EQ(lanes.playingLanes(3.5), (std::vector<uint32_t>{l1, l2}));  // branch 1 has ended: it holds C
  EXPECT_EQ(lanes.instanceAt(l1, 3.5, &isHeld), c);
  EXPECT_TRUE(isHeld);
  EXPECT_EQ(lanes.instanceAt(l2, 3.5), d);
  EXPECT_EQ(lanes.playingLanes(5.5), std::vector<uint32_t>{0});
  EXPECT_EQ(lanes.instanceAt(0, 5.5), e);
  EXPECT_EQ(lanes.instanceAt(0, 6.0), e);  // the last clip holds the program's end
  // rows: lane 0 and branch 1 never overlap (row 0); branch 2 overlaps branch 1 (row 1)
  ASSERT_EQ(lanes.rows().size(), 3u);
  EXPECT_EQ(lanes.rows()[0], 0);
  EXPECT_EQ(lanes.rows()[l1], 0);
  EXPECT_EQ(lanes.rows()[l2], 1);
}

}  // namespace
}  // namespace hanim::viewer
