// R7.4 blend modes 1, 2, 3 (D7.5) with hand-computed weights at chosen times, and R7.5 limits.
#include "pha/blend_mode.h"

#include "pha/blender.h"
#include "tests/pha/blend_support/blend_fixtures.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::blendtest;

namespace {

TEST(BlendWeights, ModesAtChosenProgressR7_4) {
  // Mode 1 (rising, base = first): cosine at x = 0.25 is 0.1464466.
  BlendWeights w = blendWeights(BlendMode::EndOfFirst, WeightFunction::Cosine, 0.25f);
  EXPECT_EQ(w.base, BlendBase::First);
  EXPECT_NEAR(w.transition, 0.1464466, 1e-6);
  EXPECT_NEAR(w.param, 0.25, 1e-6);
  // Mode 2 (peak, D7.5): first half against the first segment, second half against the second.
  w = blendWeights(BlendMode::AcrossJoint, WeightFunction::Cosine, 0.25f);
  EXPECT_EQ(w.base, BlendBase::First);
  EXPECT_NEAR(w.transition, 0.5, 1e-6);
  w = blendWeights(BlendMode::AcrossJoint, WeightFunction::Cosine, 0.5f);
  EXPECT_EQ(w.base, BlendBase::Second);
  EXPECT_NEAR(w.transition, 1.0, 1e-6);  // at the joint only the transition's midpoint shows
  w = blendWeights(BlendMode::AcrossJoint, WeightFunction::Linear, 0.875f);
  EXPECT_EQ(w.base, BlendBase::Second);
  EXPECT_NEAR(w.transition, 0.25, 1e-6);  // 1 - |2*0.875 - 1|
  // Mode 3: the transition alone, its parameter eased: cubic(0.25) = 0.15625.
  w = blendWeights(BlendMode::Insertion, WeightFunction::Cubic, 0.25f);
  EXPECT_EQ(w.base, BlendBase::None);
  EXPECT_EQ(w.transition, 1.0f);
  EXPECT_NEAR(w.param, 0.15625, 1e-6);
}

TEST(BlendMode, LimitsR7_5) {
  EXPECT_DOUBLE_EQ(transitionLimit(BlendMode::EndOfFirst, 0.6, 0.2), 0.6);
  EXPECT_DOUBLE_EQ(transitionLimit(BlendMode::AcrossJoint, 0.6, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(transitionLimit(BlendMode::Insertion, 0.6, 0.2), 0.4);
  // Mode 3 layout: L = 1, 1, 2 with T = 0.4, 0.6: segment 0 gives 0.4*1/2 = 0.2; segment 1 gives
  // 0.2 + 0.6*1/3 = 0.4; segment 2 gives 0.6*2/3 = 0.4. Total 0.8 + 0.6 + 1.6 + 0.4 + 0.6 = 4.
  const std::vector<double> L = insertionLayout({1.0, 1.0, 2.0}, {0.4, 0.6});
  EXPECT_NEAR(L[0], 0.8, 1e-12);
  EXPECT_NEAR(L[1], 0.6, 1e-12);
  EXPECT_NEAR(L[2], 1.6, 1e-12);
}

// A program of two held poses: l_shoulder at 0 deg for 1 s, then at 90 deg for 1 s, with a given
// transition of 0.4 s (tickLength 1). SLERP makes the angles exact (same axis: angles add).
struct TwoPoses {
  Timeline tl;
  Skeleton s = smallSkeleton();
  size_t shoulder = size_t(s.find("l_shoulder"));
  explicit TwoPoses(int mode, double transition = 0.4) {
    TimelineBuilder b;
    Clip a, c;
    a.name = "zero";
    a.length = 1.0f;
    a.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 0.0}, {1.0f, 0.0}}));
    c.name = "ninety";
    c.length = 1.0f;
    c.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 90.0}, {1.0f, 90.0}}));
    b.play(b.clip(a), 1.0, transition);
    b.play(b.clip(c), 1.0);
    b.setMode(mode);
    tl = b.build();
  }
  double at(Blender& p, double t) {
    Pose pose;
    p.pose(t, pose);
    return angleDeg(pose[shoulder].rotation);
  }
};

BlendSettings slerpSettings(WeightFunction f = WeightFunction::Cosine) {
  BlendSettings st;
  st.interpolation.rotation = RotationInterpolation::Slerp;
  st.weight = f;
  return st;
}

// Mode 2: window [0.8, 1.2].
//  t = 0.85: x = 0.125, transition at 0.125*90 = 11.25 deg, weight peak(0.125) = cos-rising(0.25)
//            = 0.1464466 against the first segment (0 deg): 11.25 * 0.1464466 = 1.6475 deg.
//  t = 0.9:  x = 0.25: transition 22.5 deg, weight 0.5 -> 11.25 deg.
//  t = 1.0:  x = 0.5: the transition's midpoint, 45 deg (D7.5).
//  t = 1.1:  x = 0.75: transition 67.5, weight 0.5 against the second segment (90): 78.75 deg.
TEST(BlendMode, Mode2AcrossTheJointD7_5) {
  TwoPoses f(2);
  Blender p(f.tl, f.s, slerpSettings());
  ASSERT_EQ(p.transitions().size(), 1u);
  EXPECT_NEAR(p.transitions()[0].begin, 0.8, 1e-9);
  EXPECT_NEAR(p.transitions()[0].end, 1.2, 1e-9);
  EXPECT_NEAR(f.at(p, 0.79), 0.0, 1e-3);
  EXPECT_NEAR(f.at(p, 0.85), 1.6475, 2e-3);
  EXPECT_NEAR(f.at(p, 0.9), 11.25, 2e-3);
  EXPECT_NEAR(f.at(p, 1.0), 45.0, 2e-3);
  EXPECT_NEAR(f.at(p, 1.1), 78.75, 2e-3);
  EXPECT_NEAR(f.at(p, 1.21), 90.0, 1e-3);
  // Linear weights at t = 0.85: peak 0.25 -> 11.25 * 0.25 = 2.8125 deg.
  Blender lin(f.tl, f.s, slerpSettings(WeightFunction::Linear));
  EXPECT_NEAR(f.at(lin, 0.85), 2.8125, 2e-3);
  // Per call (weight="cubic" on the call, R7.6 extension): cubic(0.25) = 0.15625 ->
  // 11.25 * 0.15625 = 1.7578 deg, whatever the program default.
  Timeline perCall = f.tl;
  perCall.instances[0].transition.weightFunction = int8_t(WeightFunction::Cubic);
  Blender cubic(perCall, f.s, slerpSettings(WeightFunction::Linear));
  EXPECT_EQ(cubic.transitions()[0].weight, WeightFunction::Cubic);
  EXPECT_NEAR(f.at(cubic, 0.85), 1.7578, 2e-3);
}

// Mode 1: window [0.6, 1.0]; at t = 0.7 (x = 0.25): transition 22.5 deg weighted 0.1464466 ->
// 3.2951 deg; t = 0.9 (x = 0.75): 67.5 * 0.8535534 = 57.6149 deg; at 1.0 the second segment starts
// untouched (90).
TEST(BlendMode, Mode1AtTheEndOfTheFirstR7_4) {
  TwoPoses f(1);
  Blender p(f.tl, f.s, slerpSettings());
  EXPECT_NEAR(p.transitions()[0].begin, 0.6, 1e-9);
  EXPECT_NEAR(p.transitions()[0].end, 1.0, 1e-9);
  EXPECT_NEAR(f.at(p, 0.59), 0.0, 1e-3);
  EXPECT_NEAR(f.at(p, 0.7), 3.2951, 2e-3);
  EXPECT_NEAR(f.at(p, 0.9), 57.6149, 2e-3);
  EXPECT_NEAR(f.at(p, 1.0), 90.0, 1e-3);
  EXPECT_NEAR(f.at(p, 1.5), 90.0, 1e-3);
}

// Mode 3: each 1 s segment gives 0.4 * 1/2 = 0.2 s: the first plays over [0, 0.8], the
// transition over [0.8, 1.2], the second over [1.2, 2.0] at rate 1/0.8 = 1.25; total still 2 s.
// At t = 0.9 (x = 0.25) the pose is 90 * cosine(0.25) = 13.1802 deg; at 1.0, 45 deg.
TEST(BlendMode, Mode3InsertionR7_4) {
  TwoPoses f(3);
  Blender p(f.tl, f.s, slerpSettings());
  EXPECT_NEAR(p.instanceSeconds(0), 0.8, 1e-9);
  EXPECT_NEAR(p.instanceStart(1), 1.2, 1e-9);
  EXPECT_NEAR(p.instanceSeconds(1), 0.8, 1e-9);
  EXPECT_NEAR(p.duration(), 2.0, 1e-12);
  EXPECT_NEAR(f.at(p, 0.9), 13.1802, 2e-3);
  EXPECT_NEAR(f.at(p, 1.0), 45.0, 2e-3);
  EXPECT_NEAR(f.at(p, 1.25), 90.0, 1e-3);
  Timeline copy = f.tl;
  p.annotate(copy);
  EXPECT_NEAR(copy.instances[1].start, 1.2, 1e-9);
  EXPECT_NEAR(copy.instances[1].rate, 1.25, 1e-9);
}

// R7.5: a given 2 s transition between 1 s segments is cut to 1 s (mode 2: the shorter one) with a
// warning naming the call; annotate() marks it clamped. In mode 1 the limit is the first's 1 s.
TEST(BlendMode, GivenLengthClampedWithWarningR7_5) {
  TwoPoses f(2, 2.0);
  Blender p(f.tl, f.s);
  ASSERT_EQ(p.transitions().size(), 1u);
  EXPECT_NEAR(p.transitions()[0].seconds, 1.0, 1e-12);
  EXPECT_NEAR(p.transitions()[0].requested, 2.0, 1e-12);
  EXPECT_EQ(p.transitions()[0].origin, TransitionOrigin::Clamped);
  ASSERT_EQ(p.diagnostics().count(Severity::Warning), 1u);
  const std::string msg = p.diagnostics().format();
  EXPECT_NE(msg.find("test.pha:3:5: warning:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[R7.5]"), std::string::npos) << msg;
  Timeline copy = f.tl;
  p.annotate(copy);
  EXPECT_EQ(copy.instances[0].transition.origin, TransitionOrigin::Clamped);
  EXPECT_NEAR(copy.instances[0].transition.seconds, 1.0, 1e-12);
  EXPECT_NEAR(copy.instances[0].transition.givenTicks, 2.0, 1e-12);
}

// A computed length above the limit is clamped silently and stays `auto` (D7.5): a 120 deg gap
// with no motion gives 120 / 30 = 4 s, limited to 1 s.
TEST(BlendMode, ComputedLengthClampedSilentlyD7_5) {
  TimelineBuilder b;
  Clip a, c;
  a.name = "zero";
  a.length = 1.0f;
  a.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 0.0}}));
  c.name = "far";
  c.length = 1.0f;
  c.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 120.0}}));
  b.play(b.clip(a), 1.0);
  b.play(b.clip(c), 1.0);
  const Timeline tl = b.build();
  Blender p(tl, smallSkeleton());
  EXPECT_NEAR(p.transitions()[0].requested, 4.0, 1e-4);
  EXPECT_NEAR(p.transitions()[0].seconds, 1.0, 1e-12);
  EXPECT_EQ(p.transitions()[0].origin, TransitionOrigin::Auto);
  EXPECT_EQ(p.diagnostics().count(Severity::Warning), 0u);
}

// R7.5: a 0.4 s clip between two transitions. Given 0.6 s each they are cut to 0.4 (the shorter
// segment) and their halves meet exactly in the middle clip: the first window ends at
// 1 + 0.2 = 1.2 and the second begins at 1.4 - 0.2 = 1.2.
TEST(BlendMode, ShortClipBetweenTwoTransitionsR7_5) {
  TimelineBuilder b;
  Clip a;
  a.name = "hold";
  a.length = 1.0f;
  a.tracks.push_back(rotXTrack("l_shoulder", {{0.0f, 0.0}}));
  const uint32_t c = b.clip(a);
  b.play(c, 1.0, 0.6);
  b.play(c, 0.4, 0.6);
  b.play(c, 1.0);
  const Timeline tl = b.build();
  Blender p(tl, smallSkeleton());
  ASSERT_EQ(p.transitions().size(), 2u);
  EXPECT_NEAR(p.transitions()[0].seconds, 0.4, 1e-12);
  EXPECT_NEAR(p.transitions()[1].seconds, 0.4, 1e-12);
  EXPECT_NEAR(p.transitions()[0].end, 1.2, 1e-12);
  EXPECT_NEAR(p.transitions()[1].begin, 1.2, 1e-12);
  EXPECT_LE(p.transitions()[0].end, p.transitions()[1].begin);
  EXPECT_EQ(p.diagnostics().count(Severity::Warning), 2u);
}

}  // namespace
