// Time warps (converters/x3d/time_warp.h): the points where a chain of ScalarInterpolators and a
// last interpolator change slope or jump, worked out by hand.
#include "converters/x3d/time_warp.h"

#include <gtest/gtest.h>

using namespace hanim::x3d;

namespace {

void expectPoints(const std::vector<WarpPoint>& got, const std::vector<WarpPoint>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x, want[i].x, 1e-12) << i;
    EXPECT_NEAR(got[i].u, want[i].u, 1e-12) << i;
    EXPECT_EQ(got[i].late, want[i].late) << i;
  }
}

}  // namespace

TEST(TimeWarp, ScalarCurveHoldsItsEndsAndStepsToTheLaterValue) {
  const ScalarCurve s{{0.2, 0.5, 0.5, 0.8}, {1, 2, 5, 6}};
  EXPECT_DOUBLE_EQ(s.at(0.0), 1);     // before the first key: the first value
  EXPECT_DOUBLE_EQ(s.at(0.35), 1.5);  // halfway 0.2 .. 0.5
  EXPECT_DOUBLE_EQ(s.at(0.5), 5);     // at the step: the later value
  EXPECT_DOUBLE_EQ(s.at(0.5, false), 2);
  EXPECT_DOUBLE_EQ(s.at(0.65), 5.5);
  EXPECT_DOUBLE_EQ(s.at(1.0), 6);  // after the last key: the last value
}

TEST(TimeWarp, WithoutWarpsThePointsAreTheKeys) {
  expectPoints(warpPoints({}, {0, 0.5, 1}), {{0, 0, true}, {0.5, 0.5, true}, {1, 1, true}});
}

// A reversal (u = 1 - f) and a last interpolator stepping at 0.3: u passes 0.3 going down at
// f = 0.7, from the later value to the earlier one.
TEST(TimeWarp, AStepCrossedDownwardsGoesFromTheLateToTheEarlyValue) {
  const ScalarCurve reverse{{0, 1}, {1, 0}};
  expectPoints(warpPoints({reverse}, {0, 0.3, 0.3, 1}),
               {{0, 1, true}, {0.7, 0.3, true}, {0.7, 0.3, false}, {1, 0, true}});
}

// A stepped warp (0 for f < .5, 1 from .5 on) makes a jump of u at f = .5; a remap (u = .25 + .5 f)
// crossing the last key .5 at f = .5.
TEST(TimeWarp, WarpStepsAndCrossings) {
  const ScalarCurve step{{0, 0.5, 0.5, 1}, {0, 0, 1, 1}};
  expectPoints(warpPoints({step}, {0, 1}), {{0, 0, true}, {0.5, 0, true}, {0.5, 1, true}, {1, 1, true}});
  const ScalarCurve remap{{0, 1}, {0.25, 0.75}};
  expectPoints(warpPoints({remap}, {0, 0.5, 1}), {{0, 0.25, true}, {0.5, 0.5, true}, {1, 0.75, true}});
}

// Two stages: the reversal, then 0 -> .8 over [0, .5] and .8 -> 1 over [.5, 1]. The second
// stage's key .5 is met at f = .5 (u1 = .5), where the composition bends: u = .8.
TEST(TimeWarp, StagesInSeries) {
  const ScalarCurve reverse{{0, 1}, {1, 0}}, bend{{0, 0.5, 1}, {0, 0.8, 1}};
  expectPoints(warpPoints({reverse, bend}, {0, 1}), {{0, 1, true}, {0.5, 0.8, true}, {1, 0, true}});
}
