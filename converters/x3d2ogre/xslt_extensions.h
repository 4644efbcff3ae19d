// The C++ maths the skeleton stylesheet calls (namespace kHanimNamespace, urn:hanim:x3d2ogre,
// usually bound to the prefix h): the bind pose the converter computed for a joint (bind_pose.h),
// as the OGRE bone writes it:
//
//   h:bind-pose(HUMANOID, JOINT) -> a node-set of one element
//       <bind-pose x y z angle ax ay az sx sy sz/>
//     x y z:      the position, metres, each a float written %.9g
//     angle:      radians in [0, pi]; ax ay az: the unit axis (identity: angle 0, axis 1 0 0);
//                 shortest round-trip doubles
//     sx sy sz:   the scale, floats written %.9g
//
// HUMANOID is the humanoid's h:index, JOINT the joint's h:index in the normalised document. An
// index that is not a whole number naming a joint, or a call outside a conversion, raises an XPath
// error, which fails the transformation.
#pragma once

#include "core/transform.h"

#include <vector>

namespace hanim::x3d {

/// Registers the functions with libxslt (global, idempotent, thread-safe; call before transforming).
void registerXsltExtensions();

/// While it lives, the functions on this thread answer from `bindPoses` (per humanoid, per joint,
/// the bone's bind transform).
class BindPoseScope {
 public:
  explicit BindPoseScope(const std::vector<std::vector<Transform>>& bindPoses);
  ~BindPoseScope();
  BindPoseScope(const BindPoseScope&) = delete;
  BindPoseScope& operator=(const BindPoseScope&) = delete;

 private:
  const std::vector<std::vector<Transform>>* previous_;
};

}  // namespace hanim::x3d
