// viewer/playback_clock: what P, B, V, Space, R, , and . and --from/--to do to time (R11.2, R11.3).
#include "viewer/playback_clock.h"

#include <gtest/gtest.h>

namespace hanim::viewer {
namespace {

TEST(PlaybackClock, AdvancesBySpeedTimesWallTimeAndWraps) {
  PlaybackClock c(10.0);
  c.advance(0.5);
  EXPECT_DOUBLE_EQ(c.time(), 0.5);
  c.faster();  // x1.25
  c.advance(2.0);
  EXPECT_DOUBLE_EQ(c.time(), 0.5 + 1.25 * 2.0);  // 3.0
  c.advance(8.0);                                // 3 + 10 = 13 -> wraps to 3
  EXPECT_NEAR(c.time(), 3.0, 1e-12);
}

TEST(PlaybackClock, PauseStopsTime) {
  PlaybackClock c(5.0);
  c.advance(1.0);
  c.togglePause();
  c.advance(1.0);
  c.advance(3.0);
  EXPECT_DOUBLE_EQ(c.time(), 1.0);
  c.togglePause();
  c.advance(1.0);
  EXPECT_DOUBLE_EQ(c.time(), 2.0);
}

TEST(PlaybackClock, FasterAndSlowerUseTheDocumentedFactorAndLimits) {
  PlaybackClock c(5.0);
  c.faster();
  c.faster();
  EXPECT_DOUBLE_EQ(c.speed(), 1.5625);  // 1.25^2
  c.slower();
  c.slower();
  c.slower();
  EXPECT_DOUBLE_EQ(c.speed(), 0.8);  // 1.25^-1
  for (int i = 0; i < 100; ++i) c.faster();
  EXPECT_DOUBLE_EQ(c.speed(), 64.0);
  for (int i = 0; i < 100; ++i) c.slower();
  EXPECT_DOUBLE_EQ(c.speed(), 1.0 / 64.0);
}

TEST(PlaybackClock, RestartReturnsToTheStartOfTheRange) {
  PlaybackClock c(5.0);
  c.advance(2.5);
  c.restart();
  EXPECT_DOUBLE_EQ(c.time(), 0.0);
  c.setRange(1.0, 2.0);
  c.advance(0.25);
  c.restart();
  EXPECT_DOUBLE_EQ(c.time(), 1.0);
}

TEST(PlaybackClock, BackwardsRunsTimeDownAndWrapsToTheEnd) {
  PlaybackClock c(4.0);
  c.seek(1.0);
  c.toggleDirection();
  c.advance(0.75);
  EXPECT_DOUBLE_EQ(c.time(), 0.25);
  c.advance(0.5);  // 0.25 - 0.5 = -0.25 -> 4 - 0.25
  EXPECT_DOUBLE_EQ(c.time(), 3.75);
}

TEST(PlaybackClock, FragmentLoopsWithinFromTo) {
  PlaybackClock c(10.0);
  c.setRange(2.0, 3.0);
  EXPECT_DOUBLE_EQ(c.time(), 2.0);  // jumped into the range
  c.advance(0.6);
  c.advance(0.6);  // 3.2 -> 2.2
  EXPECT_NEAR(c.time(), 2.2, 1e-12);
  c.seek(9.0);  // clamped to the range
  EXPECT_DOUBLE_EQ(c.time(), 3.0);
  c.setRange(5.0, 4.0);  // empty: whole animation
  EXPECT_DOUBLE_EQ(c.from(), 0.0);
  EXPECT_DOUBLE_EQ(c.to(), 10.0);
}

TEST(PlaybackClock, FrameStepsOnlyWhilePaused) {
  PlaybackClock c(1.0);
  EXPECT_FALSE(c.step(1, 0.1));
  EXPECT_DOUBLE_EQ(c.time(), 0.0);
  c.setPaused(true);
  EXPECT_TRUE(c.step(1, 0.1));
  EXPECT_TRUE(c.step(1, 0.1));
  EXPECT_NEAR(c.time(), 0.2, 1e-12);
  EXPECT_TRUE(c.step(-1, 0.1));
  EXPECT_NEAR(c.time(), 0.1, 1e-12);
}

TEST(PlaybackClock, NewLengthKeepsTimeClamped) {
  PlaybackClock c(10.0);
  c.seek(7.0);
  c.setLength(12.0);
  EXPECT_DOUBLE_EQ(c.time(), 7.0);
  c.setLength(5.0);
  EXPECT_DOUBLE_EQ(c.time(), 5.0);
}

}  // namespace
}  // namespace hanim::viewer
