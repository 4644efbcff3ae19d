// R7.6 / D7.6 weight functions at x = 0, 0.25, 0.5, 1 (and 0.75 for the mirrored halves).
#include "pha/weight_function.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hanim::pha;

namespace {

struct Expect {
  WeightFunction f;
  double x0, x25, x50, x75, x100;  // rising values, worked by hand below
};

// linear:   f = x.
// cosine:   1/2 - 1/2 cos(pi/4) = 0.5 - 0.3535534 = 0.1464466; cos(3pi/4) = -0.7071068 -> 0.8535534.
// circular: x <= 1/2: 1/2 - sqrt(1/4 - 1/16) = 0.5 - 0.4330127 = 0.0669873; x = 1/2: 0.5 - 0 = 0.5;
//           x = 3/4: 1/2 + sqrt(1/4 - 1/16) = 0.9330127; x = 1: 1/2 + sqrt(1/4) = 1.
// cubic:    3x^2 - 2x^3: 3/16 - 2/64 = 0.15625; 3*9/16 - 2*27/64 = 1.6875 - 0.84375 = 0.84375.
const Expect kExpect[] = {
    {WeightFunction::Linear, 0.0, 0.25, 0.5, 0.75, 1.0},
    {WeightFunction::Cosine, 0.0, 0.1464466, 0.5, 0.8535534, 1.0},
    {WeightFunction::Circular, 0.0, 0.0669873, 0.5, 0.9330127, 1.0},
    {WeightFunction::Cubic, 0.0, 0.15625, 0.5, 0.84375, 1.0},
};

TEST(WeightFunction, RisingValuesR7_6) {
  for (const Expect& e : kExpect) {
    SCOPED_TRACE(weightFunctionName(e.f));
    EXPECT_NEAR(risingWeight(e.f, 0.0f), e.x0, 1e-6);
    EXPECT_NEAR(risingWeight(e.f, 0.25f), e.x25, 1e-6);
    EXPECT_NEAR(risingWeight(e.f, 0.5f), e.x50, 1e-6);
    EXPECT_NEAR(risingWeight(e.f, 0.75f), e.x75, 1e-6);
    EXPECT_NEAR(risingWeight(e.f, 1.0f), e.x100, 1e-6);
  }
}

// Peak form f(2x) for x < 1/2, f(2 - 2x) after: peak(0.25) = f(0.5) = 0.5 for every function,
// peak(0.5) = f(1) = 1, peak(1) = f(0) = 0, and peak(0.125) = f(0.25), peak(0.875) = f(0.25).
TEST(WeightFunction, PeakValuesR7_6) {
  for (const Expect& e : kExpect) {
    SCOPED_TRACE(weightFunctionName(e.f));
    EXPECT_NEAR(peakWeight(e.f, 0.0f), 0.0, 1e-6);
    EXPECT_NEAR(peakWeight(e.f, 0.25f), 0.5, 1e-6);
    EXPECT_NEAR(peakWeight(e.f, 0.5f), 1.0, 1e-6);
    EXPECT_NEAR(peakWeight(e.f, 1.0f), 0.0, 1e-6);
    EXPECT_NEAR(peakWeight(e.f, 0.125f), e.x25, 1e-6);
    EXPECT_NEAR(peakWeight(e.f, 0.875f), e.x25, 1e-6);
  }
  // The spec's closed forms: linear peak 1 - |2x - 1|, cosine peak 1/2 - 1/2 cos(2 pi x).
  for (float x : {0.1f, 0.3f, 0.6f, 0.9f}) {
    EXPECT_NEAR(peakWeight(WeightFunction::Linear, x), 1.0 - std::fabs(2.0 * x - 1.0), 1e-6);
    EXPECT_NEAR(peakWeight(WeightFunction::Cosine, x), 0.5 - 0.5 * std::cos(2.0 * 3.14159265358979 * x), 1e-6);
  }
}

TEST(WeightFunction, ClampsAndIsMonotoneD7_6) {
  for (const Expect& e : kExpect) {
    EXPECT_EQ(risingWeight(e.f, -1.0f), 0.0f);
    EXPECT_EQ(risingWeight(e.f, 2.0f), 1.0f);
    EXPECT_EQ(risingWeight(e.f, std::nanf("")), 0.0f);
    float prev = 0.0f;
    for (int i = 0; i <= 1000; ++i) {
      const float v = risingWeight(e.f, float(i) / 1000.0f);
      EXPECT_GE(v, prev - 1e-7f);
      prev = v;
    }
  }
  // D7.6: zero slope at both ends for circular: f(0.001) ~ 0.001^2 (about 1e-6), far below linear.
  EXPECT_LT(risingWeight(WeightFunction::Circular, 0.001f), 1.1e-6f);
}

TEST(WeightFunction, NamesRoundTrip) {
  for (const Expect& e : kExpect) EXPECT_EQ(parseWeightFunction(weightFunctionName(e.f)), e.f);
  EXPECT_FALSE(parseWeightFunction("Cosine").has_value());
  EXPECT_FALSE(parseWeightFunction("smooth").has_value());
}

}  // namespace
