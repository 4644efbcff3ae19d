// Quaternion helpers: axis-angle, angle between, hemisphere (pha-spec R7.8), NLERP/SLERP (R7.7).
#include "core/quaternion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace hanim;

namespace {
constexpr double kPi = 3.14159265358979323846;
double deg(double r) { return r * 180.0 / kPi; }
}  // namespace

TEST(AxisAngle, NormalisesTheAxis) {
  // 90° about (0,0,2) is 90° about +Z: (cos 45°, 0, 0, sin 45°)
  const glm::dquat q = quatFromAxisAngle(glm::dvec3(0, 0, 2), kPi / 2);
  EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.z, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.x, 0.0, 1e-15);
}

TEST(AxisAngle, ZeroAxisZeroAngleIsIdentity) {
  const glm::dquat q = quatFromAxisAngle(glm::dvec3(0, 0, 0), 0.0);
  EXPECT_EQ(q.w, 1.0);
  EXPECT_EQ(q.x, 0.0);
}

TEST(AxisAngle, ZeroAxisNonZeroAngleIsAnError) {
  EXPECT_THROW(quatFromAxisAngle(glm::dvec3(0, 0, 0), 0.5), std::invalid_argument);
  EXPECT_THROW(quatFromAxisAngle(glm::dvec3(NAN, 0, 1), 0.5), std::invalid_argument);
  EXPECT_THROW(quatFromAxisAngle(glm::dvec3(0, 0, 1), std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(AxisAngle, AnglesBeyondTwoPiStayRotations) {
  // 450° about X is the same orientation as 90° about X
  const glm::dquat a = quatFromAxisAngle(glm::dvec3(1, 0, 0), 2.5 * kPi);
  const glm::dquat b = quatFromAxisAngle(glm::dvec3(1, 0, 0), 0.5 * kPi);
  EXPECT_NEAR(angleBetween(a, b), 0.0, 1e-12);
}

TEST(AxisAngle, RoundTrip) {
  const glm::dquat q = quatFromAxisAngle(glm::dvec3(1, 2, 3), 1.2);
  const AxisAngle aa = toAxisAngle(q);
  EXPECT_NEAR(aa.angle, 1.2, 1e-14);
  EXPECT_NEAR(aa.axis.x, 1 / std::sqrt(14.0), 1e-14);
  EXPECT_NEAR(aa.axis.z, 3 / std::sqrt(14.0), 1e-14);
  // the negated quaternion gives the same axis and angle
  const AxisAngle bb = toAxisAngle(-q);
  EXPECT_NEAR(bb.angle, 1.2, 1e-14);
  EXPECT_NEAR(bb.axis.y, 2 / std::sqrt(14.0), 1e-14);
}

TEST(AxisAngle, IdentityIsAngleZeroAboutX) {
  const AxisAngle aa = toAxisAngle(glm::dquat(1, 0, 0, 0));
  EXPECT_EQ(aa.angle, 0.0);
  EXPECT_EQ(aa.axis, glm::dvec3(1, 0, 0));
}

TEST(AxisAngle, NearPiIsAccurate) {
  const double a = kPi - 1e-9;
  EXPECT_NEAR(toAxisAngle(quatFromAxisAngle(glm::dvec3(0, 1, 0), a)).angle, a, 1e-14);
}

TEST(AngleBetween, IsTwoAcosAbsDot) {
  const glm::dquat a = quatFromAxisAngle(glm::dvec3(0, 0, 1), 0.3);
  const glm::dquat b = quatFromAxisAngle(glm::dvec3(0, 0, 1), 1.0);
  EXPECT_NEAR(angleBetween(a, b), 0.7, 1e-14);
  EXPECT_NEAR(angleBetween(a, -b), 0.7, 1e-14);  // sign does not matter
  // 350° and 10° are 20° apart, not 340°
  const glm::dquat c = quatFromAxisAngle(glm::dvec3(0, 1, 0), 350.0 * kPi / 180);
  const glm::dquat d = quatFromAxisAngle(glm::dvec3(0, 1, 0), 10.0 * kPi / 180);
  EXPECT_NEAR(deg(angleBetween(c, d)), 20.0, 1e-10);
}

TEST(Hemisphere, R7_8_FlipsKeysOntoThePreviousHemisphere) {
  // keys 0°, 52°, 74° about X, the last two stored negated: both must come back (2 flips)
  std::vector<glm::quat> k = {glm::quat(1, 0, 0, 0), -glm::quat(0.9f, 0.43589f, 0, 0), -glm::quat(0.8f, 0.6f, 0, 0)};
  EXPECT_EQ(makeHemisphereContinuous(k), 2);
  EXPECT_GT(k[1].w, 0.0f);
  EXPECT_GT(k[2].w, 0.0f);
  // a key already continuous is left alone
  std::vector<glm::quat> ok = {glm::quat(1, 0, 0, 0), glm::quat(0.8f, 0.6f, 0, 0)};
  EXPECT_EQ(makeHemisphereContinuous(ok), 0);
}

TEST(Interpolation, R7_7_NlerpVsSlerpAt90Degrees) {
  // pha-spec R7.7 / ogre-xml.md §5.3: t=0.25 on 0->90° gives 21.6° (nlerp) and 22.5° (slerp)
  const glm::quat a(1, 0, 0, 0);
  const glm::quat b = quatFromAxisAngle(glm::vec3(0, 0, 1), float(kPi / 2));
  const double n = deg(angleBetween(a, nlerp(a, b, 0.25f)));
  const double s = deg(angleBetween(a, slerp(a, b, 0.25f)));
  // nlerp: atan2(0.25 sin90, 0.75 + 0.25 cos90)... in quaternion space: angle = 2*atan(0.25*sin45/(0.75+0.25*cos45))
  const double expectN = deg(2 * std::atan(0.25 * std::sin(kPi / 4) / (0.75 + 0.25 * std::cos(kPi / 4))));
  EXPECT_NEAR(n, expectN, 1e-4);
  EXPECT_NEAR(n, 21.6, 0.05);
  EXPECT_NEAR(s, 22.5, 1e-4);
  EXPECT_NEAR(deg(angleBetween(a, nlerp(a, b, 0.5f))), 45.0, 1e-4);
}

TEST(Interpolation, ShortestPathAcrossTheSignFlip) {
  // b given on the other hemisphere: still a 20° turn, halfway is 10°
  const glm::quat a = quatFromAxisAngle(glm::vec3(0, 1, 0), 0.0f);
  const glm::quat b = -quatFromAxisAngle(glm::vec3(0, 1, 0), float(20 * kPi / 180));
  EXPECT_NEAR(deg(angleBetween(a, slerp(a, b, 0.5f))), 10.0, 1e-4);
  EXPECT_NEAR(deg(angleBetween(a, nlerp(a, b, 0.5f))), 10.0, 1e-4);
}

TEST(Interpolation, SlerpStableNearZeroAndNear180) {
  const glm::quat a(1, 0, 0, 0);
  const glm::quat tiny = quatFromAxisAngle(glm::vec3(1, 0, 0), 1e-7f);
  const glm::quat r = slerp(a, tiny, 0.5f);
  EXPECT_TRUE(std::isfinite(r.w) && std::isfinite(r.x));
  EXPECT_NEAR(glm::length(r), 1.0f, 1e-6f);
  // exactly 180°: dot = 0 in quaternion space; midpoint is a 90° turn
  const glm::quat half = quatFromAxisAngle(glm::vec3(0, 0, 1), float(kPi));
  const glm::quat m = slerp(a, half, 0.5f);
  EXPECT_NEAR(deg(angleBetween(a, m)), 90.0, 1e-3);
  const glm::quat m2 = slerp(a, quatFromAxisAngle(glm::vec3(0, 0, 1), float(kPi - 1e-6)), 0.5f);
  EXPECT_NEAR(deg(angleBetween(a, m2)), 90.0, 1e-3);
}
