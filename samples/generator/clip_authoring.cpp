#include "samples/generator/clip_authoring.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace hanim::samples {

namespace {

double catmullRom(double p0, double p1, double p2, double p3, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return 0.5 * ((2.0 * p1) + (-p0 + p2) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 +
                (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * t3);
}

// Non-uniform spacing: Catmull-Rom on values with tangents scaled to the neighbouring spans.
double hermite(double p1, double p2, double m1, double m2, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * p1 + (t3 - 2 * t2 + t) * m1 + (-2 * t3 + 3 * t2) * p2 + (t3 - t2) * m2;
}

}  // namespace

PeriodicCurve::PeriodicCurve(std::vector<std::pair<double, double>> points) : pts_(std::move(points)) {
  std::sort(pts_.begin(), pts_.end());
  if (pts_.size() < 2) throw std::invalid_argument("PeriodicCurve needs two points");
}

double PeriodicCurve::operator()(double phase) const {
  phase -= std::floor(phase);
  const size_t n = pts_.size();
  // The span [i, i+1] (wrapping) that holds the phase.
  size_t i = n - 1;
  for (size_t k = 0; k + 1 < n; ++k)
    if (phase >= pts_[k].first && phase < pts_[k + 1].first) i = k;
  if (phase < pts_[0].first) i = n - 1;
  auto at = [&](long k) {
    long m = ((k % long(n)) + long(n)) % long(n);
    double shift = std::floor(double(k) / double(n));
    return std::make_pair(pts_[size_t(m)].first + shift, pts_[size_t(m)].second);
  };
  auto a = at(long(i) - 1), b = at(long(i)), c = at(long(i) + 1), d = at(long(i) + 2);
  double x = phase;
  if (x < b.first) x += 1.0;
  const double span = c.first - b.first;
  const double t = (x - b.first) / span;
  const double m1 = (c.second - a.second) / (c.first - a.first) * span;
  const double m2 = (d.second - b.second) / (d.first - b.first) * span;
  (void)catmullRom;
  return hermite(b.second, c.second, m1, m2, t);
}

EaseCurve::EaseCurve(std::vector<std::pair<double, double>> points) : pts_(std::move(points)) {
  std::sort(pts_.begin(), pts_.end());
  if (pts_.empty()) throw std::invalid_argument("EaseCurve needs a point");
}

double EaseCurve::operator()(double t) const {
  const size_t n = pts_.size();
  if (n == 1 || t <= pts_.front().first) return pts_.front().second;
  if (t >= pts_.back().first) return pts_.back().second;
  size_t i = 0;
  while (i + 2 < n && t >= pts_[i + 1].first) ++i;
  const auto& b = pts_[i];
  const auto& c = pts_[i + 1];
  const double span = c.first - b.first;
  // Zero slope at the ends and at local extrema, so held poses do not overshoot.
  auto slope = [&](size_t k) {
    if (k == 0 || k + 1 == n) return 0.0;
    const double l = pts_[k].second - pts_[k - 1].second, r = pts_[k + 1].second - pts_[k].second;
    if (l * r <= 0.0) return 0.0;
    return (pts_[k + 1].second - pts_[k - 1].second) / (pts_[k + 1].first - pts_[k - 1].first);
  };
  return hermite(b.second, c.second, slope(i) * span, slope(i + 1) * span, (t - b.first) / span);
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

glm::dvec3 solePointRest(const SolePoints& sole, FootTarget::Pivot pivot) {
  switch (pivot) {
    case FootTarget::Pivot::Heel:
      return sole.heel;
    case FootTarget::Pivot::Ball:
    case FootTarget::Pivot::BallJoint:
      return sole.ball;
    case FootTarget::Pivot::Toe:
      return sole.toe;
  }
  return sole.ball;
}

SolePoints worldSole(const std::vector<JointDef>& joints, const BodyProportions& body, bool left, const Pose& pose) {
  const std::string s = left ? "l_" : "r_";
  const auto world = forwardKinematics(joints, pose);
  const SolePoints rest = solePoints(body, left);
  const int ankle = findJoint(joints, s + "talocrural");
  const int toe = findJoint(joints, s + "metatarsophalangeal_2");
  return {movePoint(joints, world, ankle, rest.heel), movePoint(joints, world, ankle, rest.ball),
          movePoint(joints, world, toe, rest.toe)};
}

double placeFoot(const std::vector<JointDef>& joints, const BodyProportions& body, bool left, const FootTarget& target,
                 Pose& pose) {
  const std::string s = left ? "l_" : "r_";
  const int hip = findJoint(joints, s + "hip"), knee = findJoint(joints, s + "knee"),
            ankle = findJoint(joints, s + "talocrural"), toe = findJoint(joints, s + "metatarsophalangeal_2");
  const glm::dvec3 cHip = joints[size_t(hip)].center, cKnee = joints[size_t(knee)].center,
                   cAnkle = joints[size_t(ankle)].center;
  const double l1 = glm::length(cKnee - cHip), l2 = glm::length(cAnkle - cKnee);
  const SolePoints sole = solePoints(body, left);
  const glm::dquat footWorld = rotY(target.yaw) * rotX(target.pitch);
  const glm::dvec3 pivotRest =
      target.pivot == FootTarget::Pivot::BallJoint ? joints[size_t(toe)].center : solePointRest(sole, target.pivot);
  const glm::dvec3 ankleWanted = target.pivotWorld + footWorld * (cAnkle - pivotRest);
  // The rest leg is not exactly straight and vertical: solve for the direction from hip to
  // ankle relative to the rest direction.
  const glm::dvec3 restDir = glm::normalize(cAnkle - cHip);
  const double restLen = glm::length(cAnkle - cHip);
  const double restKnee = std::acos(std::clamp((l1 * l1 + l2 * l2 - restLen * restLen) / (2 * l1 * l2), -1.0, 1.0));
  glm::dvec3 aim = ankleWanted;
  for (int iter = 0; iter < 30; ++iter) {
    for (const char* j : {"hip", "knee", "talocrural", "metatarsophalangeal_2"}) pose.rotations.erase(s + j);
    const auto world = forwardKinematics(joints, pose);
    const JointWorld& parent = world[size_t(joints[size_t(hip)].parent)];
    const glm::dvec3 d = glm::inverse(parent.rotation) * (aim - world[size_t(hip)].center);
    const double yawLocal =
        target.yaw - glm::degrees(std::atan2(
                         2.0 * (parent.rotation.w * parent.rotation.y + parent.rotation.x * parent.rotation.z),
                         1.0 - 2.0 * (parent.rotation.y * parent.rotation.y + parent.rotation.x * parent.rotation.x)));
    const glm::dvec3 dl = rotY(-yawLocal) * d;
    const double dist = std::clamp(glm::length(dl), std::fabs(l1 - l2) * 1.05, (l1 + l2) * (1.0 - 1e-9));
    const double kneeAngle =
        M_PI - std::acos(std::clamp((l1 * l1 + l2 * l2 - dist * dist) / (2 * l1 * l2), -1.0, 1.0)) - (M_PI - restKnee);
    const double alpha = std::acos(std::clamp((l1 * l1 + dist * dist - l2 * l2) / (2 * l1 * dist), -1.0, 1.0));
    // Direction of the wanted hip->ankle line, in the leg's sagittal plane and sideways.
    const double side =
        std::asin(std::clamp(dl.x / glm::length(dl), -1.0, 1.0)) - std::asin(std::clamp(restDir.x, -1.0, 1.0));
    const double forward = std::atan2(dl.z, -dl.y) - std::atan2(restDir.z, -restDir.y);
    // Thigh forward of the line by alpha minus the rest bend's share.
    const double restAlpha =
        std::acos(std::clamp((l1 * l1 + restLen * restLen - l2 * l2) / (2 * l1 * restLen), -1.0, 1.0));
    const double flex = forward + (alpha - restAlpha);
    pose.rotations[s + "hip"] = glm::normalize(rotY(yawLocal) * glm::angleAxis(side, glm::dvec3(0, 0, 1)) *
                                               glm::angleAxis(-flex, glm::dvec3(1, 0, 0)));
    pose.rotations[s + "knee"] = glm::angleAxis(kneeAngle, glm::dvec3(1, 0, 0));
    auto w2 = forwardKinematics(joints, pose);
    const glm::dquat shank = w2[size_t(knee)].rotation;
    pose.rotations[s + "talocrural"] = glm::normalize(glm::inverse(shank) * footWorld);
    if (toe >= 0) {
      const glm::dquat toeWorld = rotY(target.yaw) * rotX(target.toePitch);
      pose.rotations[s + "metatarsophalangeal_2"] = glm::normalize(glm::inverse(footWorld) * toeWorld);
    }
    w2 = forwardKinematics(joints, pose);
    const glm::dvec3 err = ankleWanted - w2[size_t(ankle)].center;
    if (glm::length(err) < 1e-5) return 0.0;
    aim += err;
    // Out of reach: stop pushing the aim further once the straight leg no longer follows it.
    if (glm::length(aim - ankleWanted) > 0.25) aim = ankleWanted + glm::normalize(err) * 0.25;
  }
  const auto w = forwardKinematics(joints, pose);
  return glm::length(ankleWanted - w[size_t(ankle)].center);
}

}  // namespace hanim::samples
