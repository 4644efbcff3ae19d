// The clips. Joint angle curves follow normal gait data (Winter 1991; Perry, "Gait Analysis"):
// hip about +25 deg flexion at heel strike to -10 deg extension in late stance, knee ~5-20 deg in
// stance and up to ~60 deg in swing, ankle within about +-15 deg, arm swing about +-20 deg,
// pelvic rotation and obliquity of a few degrees, and a root bob of about 1-2 cm. The legs are
// posed by inverse kinematics from foot placements, so planted feet stay put (no sliding or
// sinking); the angles above are what comes out (README lists the measured ranges).
#include "samples/generator/clip_library.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>

namespace hanim::samples {

namespace {

constexpr double kTwoPi = 6.283185307179586;

ClipDef sampleClip(const std::string& name, double seconds, int keys, const std::string& description,
                   const std::function<Pose(double)>& poseAt) {
  ClipDef c;
  c.name = name;
  c.cycleInterval = seconds;
  c.description = description;
  for (int i = 0; i < keys; ++i) {
    const double u = double(i) / double(keys - 1);
    c.keys.push_back({u, poseAt(u)});
  }
  return c;
}

ClipDef mirrorClip(const ClipDef& c, const std::string& name, const std::string& description) {
  ClipDef m = c;
  m.name = name;
  m.description = description;
  for (auto& k : m.keys) k.pose = mirrorPose(k.pose);
  return m;
}

void requireReached(double miss, const std::string& clip) {
  if (miss > 1e-3) throw std::logic_error(clip + ": a planted foot misses its place by " + std::to_string(miss) + " m");
}

// A foot planted at its default place, optionally turned about the root's vertical axis.
FootTarget restingFoot(const BodyProportions& body, bool left, double yaw, const glm::dvec3& about) {
  FootTarget t;
  t.pivot = FootTarget::Pivot::Ball;
  t.yaw = yaw;
  glm::dvec3 rest = solePoints(body, left).ball;
  glm::dvec3 axis{about.x, 0.0, about.z};
  t.pivotWorld = axis + rotY(yaw) * (rest - axis);
  return t;
}

struct GaitFeet {
  double stance, heelFlat, heelRise;  // phases of the stance events
  double pitchStrike, pitchOff, clearance;
};

// The target of one foot at its own phase psi (0 = heel strike), landing heel z for this step.
FootTarget gaitFoot(const std::vector<JointDef>& joints, const BodyProportions& body, bool left, double psi,
                    double heelZ, double stride, const GaitFeet& g) {
  const SolePoints sole = solePoints(body, left);
  const double toBall = sole.ball.z - sole.heel.z;
  const glm::dvec3 ankleRest = joints[size_t(findJoint(joints, std::string(left ? "l_" : "r_") + "talocrural"))].center;
  const glm::dvec3 ballJoint =
      joints[size_t(findJoint(joints, std::string(left ? "l_" : "r_") + "metatarsophalangeal_2"))].center;
  FootTarget t;
  if (psi < g.stance) {
    if (psi < g.heelRise) {
      t.pivot = FootTarget::Pivot::Heel;
      t.pivotWorld = {sole.heel.x, 0.0, heelZ};
      t.pitch = -g.pitchStrike * (1.0 - smoothstep(psi / g.heelFlat));
      t.toePitch = t.pitch;
    } else {
      t.pivot = FootTarget::Pivot::BallJoint;
      t.pivotWorld = {ballJoint.x, ballJoint.y, heelZ + toBall};
      t.pitch = g.pitchOff * smoothstep((psi - g.heelRise) / (g.stance - g.heelRise));
      t.toePitch = 0.0;
    }
    return t;
  }
  // Swing: the ankle travels on a cycloid-like path from toe off to the next heel strike.
  const double s = (psi - g.stance) / (1.0 - g.stance);
  const glm::dvec3 a0 =
      glm::dvec3(ballJoint.x, ballJoint.y, heelZ + toBall) + rotX(g.pitchOff) * (ankleRest - ballJoint);
  const glm::dvec3 a1 = glm::dvec3(sole.heel.x, 0.0, heelZ + stride) + rotX(-g.pitchStrike) * (ankleRest - sole.heel);
  // Hermite ease: leaves at about the body's speed, arrives gently for the heel strike.
  const double m0 = 0.7, m1 = 0.15;
  const double e = (s * s * s - 2 * s * s + s) * m0 + (-2 * s * s * s + 3 * s * s) + (s * s * s - s * s) * m1;
  glm::dvec3 ankle = a0 + (a1 - a0) * e;
  ankle.y += g.clearance * std::pow(std::sin(M_PI * s), 1.5);
  t.pitch = g.pitchOff + (-g.pitchStrike - g.pitchOff) * smoothstep((s - 0.05) / 0.8);
  // The toes stay level while the foot is still pointing down, then line up with it.
  t.toePitch = std::min(0.0, t.pitch);
  t.pivot = FootTarget::Pivot::Ball;
  t.pivotWorld = ankle - rotX(t.pitch) * (ankleRest - sole.ball);
  return t;
}

// One full gait cycle (walk or run) as a function of the right leg's phase phi.
struct GaitSpec {
  WalkStyle w;
  GaitFeet feet;
  double lean = 0.0;        // forward trunk lean at vl5, degrees
  double elbowSwing = 0.5;  // elbow flexion change with the arm swing, share of the mean
  double flightLift = 0.0;  // extra root rise in the flight phases (run), metres
  double bobPhase = 0.0;    // phase of the lowest root point
};

Pose gaitPose(const std::vector<JointDef>& joints, const BodyProportions& body, const GaitSpec& g, double phi,
              const std::string& clip) {
  const WalkStyle& w = g.w;
  Pose p;
  const double yaw = w.pelvisYaw * std::cos(kTwoPi * phi);
  const double list = -w.pelvisList * std::sin(kTwoPi * phi);
  p.rootTranslation = {0.0, -w.drop - w.bob * std::cos(2.0 * kTwoPi * (phi - g.bobPhase)), w.stride * phi};
  p.rotations["sacroiliac"] = glm::normalize(rotY(yaw) * rotZ(list));
  // The thorax turns against the pelvis; the head keeps looking ahead.
  p.rotations["vl5"] = glm::normalize(rotY(-1.6 * yaw) * rotX(g.lean));
  p.rotations["skullbase"] = glm::normalize(rotY(0.6 * yaw) * rotX(-0.6 * g.lean));
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 1;
    const double offset = left ? 0.5 : 0.0;
    const double lambda = phi - offset;
    const double landing = std::floor(lambda);
    const double psi = lambda - landing;
    const double heelZ = w.stride * (offset + landing) + w.heelAhead;
    requireReached(placeFoot(joints, body, left, gaitFoot(joints, body, left, psi, heelZ, w.stride, g.feet), p), clip);
    const SolePoints sole = worldSole(joints, body, left, p);
    if (std::min({sole.heel.y, sole.ball.y, sole.toe.y}) < -0.002)
      throw std::logic_error(clip + ": a foot goes below the floor at phase " + std::to_string(phi) + " (heel " +
                             std::to_string(sole.heel.y) + ", ball " + std::to_string(sole.ball.y) + ", toe " +
                             std::to_string(sole.toe.y) + ")");
    // The arm swings against the leg of its side: forward while that leg is back.
    const std::string s = left ? "l_" : "r_";
    const double swing = std::cos(kTwoPi * (psi - 0.5 - 0.04));
    const double sign = left ? 1.0 : -1.0;
    p.rotations[s + "shoulder"] = glm::normalize(rotZ(sign * 4.0) * rotX(-(3.0 + w.armSwing * swing)));
    p.rotations[s + "elbow"] = rotX(-(w.elbow * (1.0 + g.elbowSwing * swing)));
  }
  return p;
}

// Splits one cycle into its halves, each root track starting at x = z = 0 (the PHA root motion
// accumulates the displacement, pha-spec §8).
std::vector<ClipDef> gaitHalves(const std::vector<JointDef>& joints, const BodyProportions& body, const GaitSpec& g,
                                int keysPerHalf, const std::string& leftName, const std::string& rightName,
                                const std::string& what) {
  std::vector<ClipDef> out;
  for (int half = 0; half < 2; ++half) {
    const std::string name = half == 0 ? leftName : rightName;
    const double start = 0.5 * half;
    ClipDef c = sampleClip(name, g.w.cycle / 2.0, keysPerHalf + 1,
                           what + (half == 0 ? ": the left foot swings forward" : ": the right foot swings forward"),
                           [&](double u) { return gaitPose(joints, body, g, start + 0.5 * u, name); });
    const glm::dvec3 first = c.keys.front().pose.rootTranslation;
    for (auto& k : c.keys) {
      k.pose.rootTranslation.z -= first.z;
      k.pose.rootTranslation.x -= first.x;
    }
    out.push_back(c);
  }
  return out;
}

GaitFeet walkFeet(const WalkStyle& w) {
  return {w.stanceFraction, 0.08, 0.38, w.heelStrikePitch, w.toeOffPitch, w.clearance};
}

}  // namespace

WalkStyle normalWalk() { return WalkStyle{}; }

WalkStyle coolWalk() {
  WalkStyle w;
  w.stride = 1.36;
  w.stanceFraction = 0.60;
  w.cycle = 1.25;
  w.armSwing = 32.0;
  w.elbow = 24.0;
  w.pelvisYaw = 6.0;
  w.pelvisList = 4.5;
  w.bob = 0.016;
  w.toeOffPitch = 52.0;
  w.heelAhead = 0.255;
  w.drop = 0.040;
  w.clearance = 0.045;
  return w;
}

std::vector<ClipDef> walkClips(const std::vector<JointDef>& joints, const BodyProportions& body, const WalkStyle& style,
                               int keysPerHalf) {
  GaitSpec g{style, walkFeet(style)};
  return gaitHalves(joints, body, g, keysPerHalf, "left_step", "right_step", "walk");
}

namespace {

std::vector<ClipDef> runClips(const std::vector<JointDef>& joints, const BodyProportions& body) {
  GaitSpec g;
  g.w.stride = 1.80;
  g.w.cycle = 0.72;
  g.w.armSwing = 30.0;
  g.w.elbow = 80.0;
  g.w.pelvisYaw = 5.0;
  g.w.pelvisList = 3.0;
  g.w.bob = 0.030;
  g.w.heelAhead = 0.10;
  g.w.drop = 0.045;
  g.feet = {0.36, 0.04, 0.07, 5.0, 55.0, 0.20};  // forefoot running: the heel lifts early
  g.lean = 8.0;
  g.elbowSwing = 0.12;
  g.bobPhase = 0.18;
  return gaitHalves(joints, body, g, 16, "left_run_step", "right_run_step", "run");
}

// A turn on the spot to the left by `degrees`, in `stepsPerFoot` small steps of each foot (left
// first, then right, alternating); every foot step turns that foot by degrees / stepsPerFoot
// about the vertical through the root, and the body's yaw follows the mean of the feet.
ClipDef turnLeft(const std::vector<JointDef>& joints, const BodyProportions& body, const std::string& name,
                 double degrees, int stepsPerFoot, double seconds, const std::string& description) {
  const glm::dvec3 axis = joints[0].center;
  const double slot = 1.0 / (2.0 * stepsPerFoot);  // the share of the clip one foot step takes
  auto footYaw = [&](double u, bool left) {
    double y = 0.0;
    for (int k = 0; k < stepsPerFoot; ++k) {
      const double start = (2 * k + (left ? 0 : 1)) * slot;
      y += degrees / stepsPerFoot * smoothstep((u - start) / slot);
    }
    return y;
  };
  auto lift = [&](double u, bool left) {
    double h = 0.0;
    for (int k = 0; k < stepsPerFoot; ++k) {
      const double x = (u - (2 * k + (left ? 0 : 1)) * slot) / slot;
      if (x > 0.0 && x < 1.0) h += std::sin(M_PI * x);
    }
    return h;
  };
  return sampleClip(name, seconds, 20 * stepsPerFoot + 1, description, [&](double u) {
    Pose p;
    const double yl = footYaw(u, true), yr = footYaw(u, false);
    p.rotations["humanoid_root"] = rotY(0.5 * (yl + yr));
    p.rootTranslation = {0.0, -0.012 * (lift(u, true) + lift(u, false)) - 0.012 * std::sin(M_PI * u), 0.0};
    p.rotations["vl5"] = rotY(0.25 * (yl - yr));
    p.rotations["skullbase"] = rotY(0.3 * (yl - yr));
    for (int side = 0; side < 2; ++side) {
      const bool isLeft = side == 0;
      FootTarget t = restingFoot(body, isLeft, isLeft ? yl : yr, axis);
      const double h = lift(u, isLeft);
      t.pivotWorld.y += 0.07 * h;
      t.pitch = 12.0 * h;
      t.toePitch = t.pitch;
      requireReached(placeFoot(joints, body, isLeft, t, p), name);
      const std::string s = isLeft ? "l_" : "r_";
      const double sign = isLeft ? 1.0 : -1.0;
      const double other = lift(u, !isLeft);
      p.rotations[s + "shoulder"] = glm::normalize(rotZ(sign * 5.0 * (h + other)) * rotX(-8.0 * other));
      p.rotations[s + "elbow"] = rotX(-10.0 * (h + other));
    }
    return p;
  });
}

std::vector<ClipDef> turnClips(const std::vector<JointDef>& joints, const BodyProportions& body) {
  ClipDef left =
      turnLeft(joints, body, "turn_left", 90.0, 2, 2.4, "turn 90 degrees to the left on the spot, in four small steps");
  return {left, mirrorClip(left, "turn_right", "turn 90 degrees to the right on the spot, in four small steps")};
}

// Halves of a quarter turn: 45 degrees each, one step of each foot; they start and end in the
// default pose (turned), so a half repeated twice is a seamless 90 degree turn (root motion).
std::vector<ClipDef> turnHalfClips(const std::vector<JointDef>& joints, const BodyProportions& body) {
  ClipDef left = turnLeft(joints, body, "turn_left_half", 45.0, 1, 1.2,
                          "turn 45 degrees to the left on the spot, in two small steps");
  return {left, mirrorClip(left, "turn_right_half", "turn 45 degrees to the right on the spot, in two small steps")};
}

ClipDef jumpClip(const std::vector<JointDef>& joints, const BodyProportions& body) {
  // Crouch, take off, fly, land, recover. Root height in metres against the default pose.
  const EaseCurve rootY({{0.0, 0.0},
                         {0.30, -0.17},
                         {0.40, 0.015},
                         {0.52, 0.22},
                         {0.62, 0.015},
                         {0.72, -0.13},
                         {0.88, -0.01},
                         {1.0, 0.0}});
  const EaseCurve heelUp({{0.0, 0.0}, {0.33, 0.0}, {0.40, 32.0}, {0.52, 40.0}, {0.62, 25.0}, {0.67, 0.0}, {1.0, 0.0}});
  const EaseCurve tuck({{0.40, 0.0}, {0.50, 0.10}, {0.62, 0.0}});
  const EaseCurve armFlex(
      {{0.0, 0.0}, {0.30, -45.0}, {0.42, 150.0}, {0.52, 160.0}, {0.64, 60.0}, {0.74, 20.0}, {1.0, 0.0}});
  const EaseCurve lean({{0.0, 0.0}, {0.30, 28.0}, {0.42, 0.0}, {0.52, -4.0}, {0.62, 5.0}, {0.72, 22.0}, {1.0, 0.0}});
  const EaseCurve envelope({{0.0, 0.0}, {0.2, 1.0}, {0.85, 1.0}, {1.0, 0.0}});
  return sampleClip("jump", 1.8, 46, "crouch, jump straight up, land softly and stand up", [&](double u) {
    Pose p;
    const double env = envelope(u);
    p.rootTranslation = {0.0, rootY(u), -0.35 * std::max(0.0, -rootY(u))};
    p.rotations["humanoid_root"] = rotX(lean(u));
    p.rotations["vl5"] = rotX(0.3 * lean(u));
    p.rotations["skullbase"] = rotX(-0.6 * lean(u));
    const bool airborne = u > 0.40 && u < 0.62;
    for (int side = 0; side < 2; ++side) {
      const bool left = side == 0;
      FootTarget t = restingFoot(body, left, 0.0, joints[0].center);
      t.pitch = heelUp(u);
      t.toePitch = 0.0;
      if (airborne) {
        // The legs keep their take-off length and tuck a little; the feet rise with the root.
        t.pivotWorld.y = rootY(u) - 0.015 + tuck(u);
        t.toePitch = 0.5 * t.pitch;
      }
      placeFoot(joints, body, left, t, p);
      const std::string s = left ? "l_" : "r_";
      const double sign = left ? 1.0 : -1.0;
      p.rotations[s + "shoulder"] = glm::normalize(rotZ(sign * 6.0 * env) * rotX(-armFlex(u)));
      p.rotations[s + "elbow"] = rotX(-(10.0 * env + 0.1 * std::fabs(armFlex(u))));
    }
    return p;
  });
}

ClipDef armSwingClip(bool left) {
  const EaseCurve flex({{0.0, 0.0}, {0.25, 55.0}, {0.75, -35.0}, {1.0, 0.0}});
  const std::string s = left ? "l_" : "r_";
  return sampleClip(std::string(left ? "left" : "right") + "_arm_swing", 1.6, 33,
                    std::string("swing the ") + (left ? "left" : "right") + " arm forward and back", [=](double u) {
                      Pose p;
                      p.rotations[s + "shoulder"] = rotX(-flex(u));
                      p.rotations[s + "elbow"] = rotX(-(8.0 + 0.2 * std::fabs(flex(u))));
                      p.rotations["vl5"] = rotY((left ? -1.0 : 1.0) * 0.08 * flex(u));
                      return p;
                    });
}

ClipDef waveClip() {
  const EaseCurve raise({{0.0, 0.0}, {0.22, 1.0}, {0.80, 1.0}, {1.0, 0.0}});
  return sampleClip("wave", 3.0, 61, "raise the right arm and wave", [&](double u) {
    Pose p;
    const double r = raise(u);
    const double wave = (u > 0.22 && u < 0.80) ? std::sin(kTwoPi * 3.0 * (u - 0.22) / 0.58) : 0.0;
    p.rotations["r_shoulder"] = glm::normalize(rotZ(-(135.0 * r + 12.0 * wave * r)) * rotX(-15.0 * r));
    p.rotations["r_elbow"] = rotX(-25.0 * r);
    p.rotations["r_radiocarpal"] = rotZ(-15.0 * wave * r);
    p.rotations["vl5"] = rotZ(4.0 * r);
    p.rotations["skullbase"] = rotY(-10.0 * r);
    return p;
  });
}

ClipDef squatClip(const std::vector<JointDef>& joints, const BodyProportions& body) {
  const EaseCurve depth({{0.0, 0.0}, {0.45, 1.0}, {0.55, 1.0}, {1.0, 0.0}});
  return sampleClip(
      "squat", 2.6, 41, "squat down with the arms forward, heels on the ground, and stand up", [&](double u) {
        Pose p;
        const double d = depth(u);
        p.rootTranslation = {0.0, -0.34 * d * body.height / 1.65, -0.10 * d};
        p.rotations["humanoid_root"] = rotX(35.0 * d);
        p.rotations["vl5"] = rotX(-10.0 * d);
        p.rotations["skullbase"] = rotX(-20.0 * d);
        for (int side = 0; side < 2; ++side) {
          const bool left = side == 0;
          requireReached(placeFoot(joints, body, left, restingFoot(body, left, 0.0, joints[0].center), p), "squat");
          const std::string s = left ? "l_" : "r_";
          p.rotations[s + "shoulder"] = rotX(-(60.0 * d));
        }
        return p;
      });
}

ClipDef bowClip(const std::vector<JointDef>& joints, const BodyProportions& body) {
  const EaseCurve bend({{0.0, 0.0}, {0.40, 1.0}, {0.60, 1.0}, {1.0, 0.0}});
  return sampleClip("bow", 2.4, 37, "bow from the hips and straighten up", [&](double u) {
    Pose p;
    const double b = bend(u);
    p.rotations["humanoid_root"] = rotX(32.0 * b);
    p.rootTranslation = {0.0, -0.01 * b, -0.06 * b};
    p.rotations["vl5"] = rotX(12.0 * b);
    p.rotations["skullbase"] = rotX(8.0 * b);
    for (int side = 0; side < 2; ++side) {
      const bool left = side == 0;
      requireReached(placeFoot(joints, body, left, restingFoot(body, left, 0.0, joints[0].center), p), "bow");
      // The arms keep hanging towards the ground.
      p.rotations[std::string(left ? "l_" : "r_") + "shoulder"] = rotX(-38.0 * b);
    }
    return p;
  });
}

ClipDef idleClip(const std::vector<JointDef>& joints, const BodyProportions& body) {
  return sampleClip("idle", 4.0, 41, "stand at ease: breathing and a slow sway", [&](double u) {
    Pose p;
    const double sway = std::sin(kTwoPi * u), breath = std::sin(2.0 * kTwoPi * u);
    p.rootTranslation = {0.012 * sway, -0.004 + 0.002 * breath, 0.0};
    p.rotations["humanoid_root"] = rotZ(-0.8 * sway);
    p.rotations["vl5"] = glm::normalize(rotZ(1.2 * sway) * rotX(-1.0 * breath));
    p.rotations["skullbase"] = glm::normalize(rotY(3.0 * std::sin(kTwoPi * u + 1.0)) * rotX(1.5 * breath));
    for (int side = 0; side < 2; ++side) {
      const bool left = side == 0;
      requireReached(placeFoot(joints, body, left, restingFoot(body, left, 0.0, joints[0].center), p), "idle");
      const std::string s = left ? "l_" : "r_";
      const double sign = left ? 1.0 : -1.0;
      p.rotations[s + "shoulder"] = glm::normalize(rotZ(sign * (2.0 + 0.8 * breath)) * rotX(-2.0));
      p.rotations[s + "elbow"] = rotX(-8.0);
    }
    return p;
  });
}

ClipDef armCirclesClip() {
  // A loopable cycle: the arms held out to the sides (abducted 90 degrees) draw circles forwards.
  return sampleClip("arm_circles", 1.6, 33, "arms out to the sides, small circles forwards (loops)", [](double u) {
    Pose p;
    const double a = kTwoPi * u;
    for (int side = 0; side < 2; ++side) {
      const bool left = side == 0;
      const double sign = left ? 1.0 : -1.0;
      const std::string s = left ? "l_" : "r_";
      p.rotations[s + "shoulder"] =
          glm::normalize(rotX(-18.0 * std::sin(a)) * rotZ(sign * (90.0 + 18.0 * std::cos(a))));
      p.rotations[s + "elbow"] = rotX(-5.0);
    }
    return p;
  });
}

ClipDef sideBendClip(bool left) {
  const EaseCurve bend({{0.0, 0.0}, {0.40, 1.0}, {0.60, 1.0}, {1.0, 0.0}});
  const double sign = left ? 1.0 : -1.0;  // bending towards +X (the left) is a negative turn about Z
  const std::string up = left ? "r_" : "l_";
  return sampleClip(std::string("side_bend_") + (left ? "left" : "right"), 2.4, 37,
                    std::string("bend the trunk to the ") + (left ? "left" : "right") + ", the other arm over the head",
                    [=](double u) {
                      Pose p;
                      const double b = bend(u);
                      p.rotations["vl5"] = rotZ(-sign * 24.0 * b);
                      p.rotations["vl3"] = rotZ(-sign * 6.0 * b);
                      p.rotations["vl1"] = rotZ(-sign * 5.0 * b);
                      p.rotations["vt10"] = rotZ(-sign * 4.0 * b);
                      p.rotations["skullbase"] = rotZ(sign * 8.0 * b);
                      // The far arm abducts over the head (a negative turn about Z for the right arm).
                      p.rotations[up + "shoulder"] = rotZ(-sign * 160.0 * b);
                      p.rotations[up + "elbow"] = rotX(-20.0 * b);
                      return p;
                    });
}

ClipDef kneeRaiseClip(bool left) {
  const EaseCurve lift({{0.0, 0.0}, {0.40, 1.0}, {0.60, 1.0}, {1.0, 0.0}});
  const std::string s = left ? "l_" : "r_", o = left ? "r_" : "l_";
  return sampleClip(std::string("knee_raise_") + (left ? "left" : "right"), 2.0, 33,
                    std::string("raise the ") + (left ? "left" : "right") + " knee to hip height, opposite arm forward",
                    [=](double u) {
                      Pose p;
                      const double l = lift(u);
                      p.rotations[s + "hip"] = rotX(-90.0 * l);
                      p.rotations[s + "knee"] = rotX(95.0 * l);
                      p.rotations[s + "talocrural"] = rotX(15.0 * l);
                      p.rotations[o + "shoulder"] = rotX(-50.0 * l);
                      p.rotations[o + "elbow"] = rotX(-60.0 * l);
                      p.rotations[s + "shoulder"] = rotX(20.0 * l);
                      p.rotations["vl5"] = rotX(-3.0 * l);
                      return p;
                    });
}

}  // namespace

std::vector<ClipFile> clipLibrary(const std::vector<JointDef>& joints, const BodyProportions& body) {
  std::vector<ClipFile> files;
  files.push_back({"feet_movements1/Steps.x3d", "Steps: a normal walk cycle in two halves",
                   walkClips(joints, body, normalWalk(), 16)});
  files.push_back({"feet_movements2/Cool_Steps.x3d", "Cool_Steps: a long-striding walk with a big arm swing",
                   walkClips(joints, body, coolWalk(), 16)});
  files.push_back(
      {"basic_movements/Turn_Steps.x3d", "Turn_Steps: 90 degree turns on the spot", turnClips(joints, body)});
  files.push_back({"basic_movements/turn_clips.x3d",
                   "turn_clips: 45 degree half turns (basic_movements.Turns uses them)", turnHalfClips(joints, body)});
  files.push_back({"running/Run.x3d", "Run: a running cycle in two halves", runClips(joints, body)});
  files.push_back({"jumping/Jump.x3d", "Jump: a vertical jump", {jumpClip(joints, body)}});
  files.push_back(
      {"arm_movements/Arms.x3d", "Arms: arm swings and a wave", {armSwingClip(true), armSwingClip(false), waveClip()}});
  files.push_back({"body_movements/Body.x3d",
                   "Body: squat, bow and idle",
                   {squatClip(joints, body), bowClip(joints, body), idleClip(joints, body)}});
  files.push_back(
      {"exercises/Exercises.x3d",
       "Exercises: moves for a morning routine",
       {armCirclesClip(), sideBendClip(true), sideBendClip(false), kneeRaiseClip(true), kneeRaiseClip(false)}});
  return files;
}

}  // namespace hanim::samples
