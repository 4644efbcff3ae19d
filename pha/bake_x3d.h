// `pha bake --format x3d`: the baked clip on an H-Anim 2.0 humanoid in an X3D 4.0 scene, written by
// core's X3D writer (core/x3d_writer.h): the joints nested as in the skeleton (center = the joint's
// model-space bind position, rotation 0 0 1 0 in the default pose, R3.3), a small sphere in the
// segment of each standard joint so a browser shows the figure, one looping TimeSensor (DEF = the
// clip's name) and an OrientationInterpolator per animated joint (plus a PositionInterpolator where
// it translates), ROUTEd to the joints' rotation / translation: the "compiled" animation of
// pha-spec §2.
//
// Mapping: a bone's local pose L relative to its parent becomes the X3D joint fields that give
// the same deformation relative to the bind pose: with B the model bind transforms,
// D = B(parent) * L * B(joint)^-1; rotation = rotation of D, translation = t(D) - c + R(D) c
// (c = center). With identity bind rotations this is simply rotation = L's rotation, translation =
// L's translation minus the bind offset. Scale is not written (clips rotate, R3.7).
#pragma once

#include "core/clip.h"
#include "core/skeleton.h"

#include <string>

namespace hanim::pha {

/// The X3D document text. Deterministic (numbers with 7 decimals). Joint names are made XML-safe
/// (characters other than letters, digits, '_' and '-' become '_').
std::string bakeX3d(const Skeleton& skeleton, const Clip& baked, const std::string& humanoidName);

/// The X3D joint fields for one local pose (the mapping above); exposed for tests.
struct X3dJointPose {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};
X3dJointPose x3dJointPose(const Transform& parentBindModel, const Transform& local, const Transform& bindModel);

}  // namespace hanim::pha
