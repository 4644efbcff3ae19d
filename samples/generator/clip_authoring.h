// Tools for authoring the sample clips: keyed poses, smooth curves through gait data, and leg
// inverse kinematics that plants a foot on the ground (so feet neither slide nor sink).
#pragma once

#include "samples/generator/body.h"
#include "samples/generator/pose.h"

#include <string>
#include <utility>
#include <vector>

namespace hanim::samples {

/// One key of a clip: a pose at a fraction of the cycle (X3D interpolator `key`, hanim.md §6.2).
struct ClipKey {
  double fraction = 0.0;  ///< in [0, 1], non-decreasing along the clip
  Pose pose;
};

/// A clip as the X3D file holds it: one TimeSensor (DEF = name) and one interpolator per joint.
struct ClipDef {
  std::string name;            ///< TimeSensor DEF and the OGRE animation name
  double cycleInterval = 1.0;  ///< seconds, > 0
  std::string description;     ///< one line for the file's comments
  std::vector<ClipKey> keys;
};

/// A smooth periodic curve through (phase, value) points with phases in [0, 1): Catmull-Rom
/// through the points, wrapping at 1. Used for joint angles from gait tables.
class PeriodicCurve {
 public:
  explicit PeriodicCurve(std::vector<std::pair<double, double>> points);
  double operator()(double phase) const;

 private:
  std::vector<std::pair<double, double>> pts_;
};

/// A smooth non-periodic curve through (time, value) points, held outside the first and last
/// (Catmull-Rom with the end tangents set to zero, so poses start and end at rest).
class EaseCurve {
 public:
  explicit EaseCurve(std::vector<std::pair<double, double>> points);
  double operator()(double t) const;

 private:
  std::vector<std::pair<double, double>> pts_;
};

/// 3x^2 - 2x^3 on x clamped to [0, 1].
double smoothstep(double x);

/// Where one foot should be: it turns about the world axis Y by `yaw` degrees and pitches by
/// `pitch` degrees (positive: heel up, toes down), rigidly about one of its sole points, which is
/// placed at `pivotWorld`. `toePitch` is the toes' own pitch in the world (0 = flat).
struct FootTarget {
  /// The point the foot turns about: a sole point, or the centre of the ball-of-foot joint
  /// (metatarsophalangeal_2), about which the foot rolls onto the toes while they stay flat.
  enum class Pivot { Heel, Ball, Toe, BallJoint } pivot = Pivot::Ball;
  glm::dvec3 pivotWorld{0.0};
  double yaw = 0.0;
  double pitch = 0.0;
  double toePitch = 0.0;
};

/// The world position of a sole point for a foot whose rest sole points are `sole`.
glm::dvec3 solePointRest(const SolePoints& sole, FootTarget::Pivot pivot);

/// Sets hip, knee, ankle and (when present) toe rotations of one leg so that the foot reaches
/// `target`, given the rest of the pose (root, pelvis) already in `pose`. Solved analytically in
/// the leg's plane and refined by forward kinematics until the ankle is within 0.01 mm. A target
/// beyond reach straightens the leg towards it. Returns the distance (metres) by which the ankle
/// misses its target (0 when reached).
double placeFoot(const std::vector<JointDef>& joints, const BodyProportions& body, bool left, const FootTarget& target,
                 Pose& pose);

/// The foot's sole points (heel, ball, toe) in the world for `pose`.
SolePoints worldSole(const std::vector<JointDef>& joints, const BodyProportions& body, bool left, const Pose& pose);

}  // namespace hanim::samples
