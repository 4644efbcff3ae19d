// The OGRE bind pose of an X3D humanoid (hanim.md §4.5, docs/x3d2ogre.md "Bind pose"): per joint
// the bone's local and model-space transforms in the bind pose and in the file's default pose.
//
// Each bone frame is the X3D joint frame moved to its pivot: bone local = T(translation + center -
// parentCenter) · R(rotation) · S(scale); the humanoid's own transform is composed into every
// top-level bone. Skinned humanoids are bound in the skin's binding pose (identity joint
// transforms for skeletalConfiguration BASIC, jointBinding* otherwise), and their clips carry the
// default pose (clip_keys.h).
#pragma once

#include "converters/x3d/humanoid.h"
#include "core/diagnostics.h"
#include "core/transform.h"

#include <glm/gtc/quaternion.hpp>

#include <optional>
#include <vector>

namespace hanim::x3d {

/// A translation-rotation-scale transform in double (the model stores float; composition is done
/// in double and rounded once).
struct Trs {
  glm::dvec3 t{0.0};
  glm::dquat r{1, 0, 0, 0};
  glm::dvec3 s{1.0};
};

/// p · l (scale per component, no shear: exact for uniform scales, as OGRE composes).
Trs compose(const Trs& p, const Trs& l);
/// Inverse of a TRS. Exact for uniform scale; with non-uniform scale the true inverse S^-1 R^-1 is
/// not a TRS, and this is the closest one (R^-1, 1/S) — callers warn.
Trs inverse(const Trs& x);
glm::dmat4 matrixOf(const Trs& x);
/// Rounded to float once (the rotation normalised).
Transform toFloat(const Trs& x);
bool isIdentity(const Trs& x);
/// True when the transforms differ by more than 1e-9 (metres, radians, scale).
bool differs(const Trs& a, const Trs& b);

/// A rotation field (axis, angle in radians) as a unit quaternion; a zero axis with a zero angle is
/// the identity. Throws InputError ("x3d.rotation") at `where` for a zero axis with another angle.
glm::dquat fieldQuat(const glm::dvec4& rotation, const Place& where);
/// The humanoid's own transform as TRS: T(t) C R S C^-1 = translation t + c - R(S c)
/// (scaleOrientation cannot be expressed; buildBindPose warns).
Trs humanoidTrs(const TransformFields& f, const Place& where);
/// Bone local transform of a joint with these field values: T(translation + center - parentCenter) R S.
Trs jointLocal(const glm::dvec3& translation, const glm::dquat& rotation, const glm::dvec3& scale,
               const glm::dvec3& center, const glm::dvec3& parentCenter);

/// The bind pose of one humanoid; every vector is indexed like Humanoid::joints.
struct BindPose {
  /// Per joint found below a segment or grouping node of its parent (HumanoidJoint::via): the
  /// transform of those nodes, between the parent joint's frame and this joint's; nullopt for a
  /// joint in its parent's children.
  std::vector<std::optional<Trs>> offset;
  std::vector<Trs> bindLocal;            ///< bone local in the bind pose (relative to the parent bone)
  std::vector<Trs> restLocal;            ///< bone local in the file's default pose
  std::vector<Trs> bindModel;            ///< bone model-space transform in the bind pose
  std::vector<glm::dvec3> parentCenter;  ///< the parent joint's center (0 for top-level joints)
  std::vector<glm::dquat> restRotation;  ///< the joint's rotation field as a quaternion
  Trs humanoid;                          ///< the humanoid's own transform in the default pose
  /// The humanoid's uniform scale, baked into every bone translation of the bind pose and the
  /// clips so that no bone carries a scale the source's joints do not have (docs/x3d2ogre.md
  /// "Humanoid scale"); 1 when that scale is not uniform or is animated: then the top-level bones
  /// carry it.
  double unitScale = 1.0;
  /// `humanoid` without the baked scale: what top-level bones compose with.
  Trs placement;
  /// The bind pose is the skin's binding pose (a skinned humanoid), not the default pose.
  bool skinBind = false;
  /// bindLocal rounded to float: the bones' OGRE bind transforms.
  std::vector<Transform> bones;
};

/// Bone local transform of joint `i` with these field values (the joint's translation, rotation,
/// scale and center): jointLocal() relative to its parent's center, with the joint's offset
/// (BindPose::offset) in between when it has one: T(-parentCenter) · offset · T(translation +
/// center) · R · S; its translation times BindPose::unitScale.
Trs boneLocal(const BindPose& b, size_t i, const glm::dvec3& translation, const glm::dquat& rotation,
              const glm::dvec3& scale, const glm::dvec3& center);

/// The bind pose of `h`; `scaleAnimated`: a clip animates the humanoid's own scale (then it is not
/// baked). Warnings (rules "ogre.scale", "hanim.binding") go to `diags`; malformed rotations throw
/// InputError ("x3d.rotation").
BindPose buildBindPose(const Humanoid& h, Diagnostics& diags, bool scaleAnimated = false);

/// Per joint, the model-space matrix of its children's frame in the bind pose (the frame its
/// Segment shapes are written in): the bone's bind model transform times S(unitScale) T(-center).
std::vector<glm::dmat4> jointChildFrames(const Humanoid& h, const BindPose& bind);

}  // namespace hanim::x3d
