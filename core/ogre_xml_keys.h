// How OGRE XML stores poses, shared by the writer, the reader and canonicalise() (ogre_xml.h):
// rotations as an angle and an axis, keys as deltas from the bone's bind pose (ogre-xml.md §5.2).
// The writer computes in double and prints the shortest text that reads back to the same double,
// so these functions on the doubles are what a written file gives back when it is read.
#pragma once

#include "core/quaternion.h"
#include "core/transform.h"

namespace hanim {

/// OGRE's orientation for an <axis> and angle (radians) as written: FromAngleAxis on the raw axis
/// (OGRE does not normalise it), then normalised. A zero axis with a zero angle is the identity;
/// callers reject a zero axis with another angle.
glm::dquat ogreRotation(double angle, const glm::dvec3& axis);

/// A key as written: translate = key - bind, rotate = axis-angle of bind^-1 * key (angle in
/// [0, pi]), scale = key / bind (componentwise; the bind scale must not be 0).
struct KeyDelta {
  glm::dvec3 translate{0.0};
  AxisAngle rotate;
  glm::dvec3 scale{1.0};
};
KeyDelta keyDelta(const Transform& key, const Transform& bind);

/// The key a delta gives back (the reader's computation): bind + translate, bind * rotate, bind * scale,
/// in double, rounded to float once.
Transform keyFromDelta(const glm::dvec3& translate, const glm::dquat& rotate, const glm::dvec3& scale,
                       const Transform& bind);

}  // namespace hanim
