// Poses of a generated humanoid and their forward kinematics (hanim.md §4.1: in the default pose
// every joint frame is the humanoid frame, so a joint turns its subtree about its `center`).
#pragma once

#include "samples/generator/body.h"

#include <glm/gtc/quaternion.hpp>

#include <map>
#include <string>
#include <vector>

namespace hanim::samples {

/// One pose: joint rotations relative to the default pose (R3.8) and the root translation (R3.7).
/// A joint not in `rotations` keeps the identity.
struct Pose {
  std::map<std::string, glm::dquat> rotations;  ///< by joint name; unit quaternions
  glm::dvec3 rootTranslation{0.0};              ///< humanoid_root translation, metres

  glm::dquat rotation(const std::string& joint) const;
  /// Multiplies `q` onto the joint's rotation (applied after, i.e. in the parent's frame).
  void turn(const std::string& joint, const glm::dquat& q);
};

/// Rotations about the humanoid's axes (degrees), +X = the humanoid's left: rotX(-a) swings a
/// hanging limb forward by a degrees, rotX(+a) bends a knee by a degrees.
glm::dquat rotX(double degrees);
glm::dquat rotY(double degrees);
glm::dquat rotZ(double degrees);

/// World placement of every joint: its accumulated rotation and where its centre went.
struct JointWorld {
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 center{0.0};
};
std::vector<JointWorld> forwardKinematics(const std::vector<JointDef>& joints, const Pose& pose);

/// Where a point that rests at `rest` and moves with joint `joint` is in `world`.
glm::dvec3 movePoint(const std::vector<JointDef>& joints, const std::vector<JointWorld>& world, int joint,
                     const glm::dvec3& rest);

/// The left/right mirror of a pose: l_ and r_ swapped, rotations reflected in the YZ plane
/// (x axis component kept, y and z negated), root x negated.
Pose mirrorPose(const Pose& pose);
/// The mirror name of a joint (l_x <-> r_x; others unchanged).
std::string mirrorName(const std::string& joint);

}  // namespace hanim::samples
