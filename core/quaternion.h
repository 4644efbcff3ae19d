// Quaternion helpers on GLM (float, w-first glm::quat).
//
// Conventions: quaternions are unit length and rotate vectors as q * v. Angles are radians.
// Sources: hemisphere continuity is pha-spec R7.8; NLERP/SLERP R7.7 (and D7.7 for blending).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <vector>

namespace hanim {

/// An axis-angle rotation as X3D's SFRotation and OGRE's <rotation> write it.
struct AxisAngle {
  glm::dvec3 axis{0.0, 0.0, 1.0};  ///< unit length after toAxisAngle(); any length on input
  double angle = 0.0;              ///< radians; toAxisAngle() returns [0, pi]
};

/// Builds the unit quaternion of a rotation by `angle` radians about `axis`.
/// The axis is normalised first (OGRE does not do this: a non-unit axis changes the angle there).
/// A zero axis (|axis| < 1e-12) with a zero angle (|angle| < 1e-12) is the identity; a zero axis
/// with a non-zero angle throws std::invalid_argument. NaN or infinite input throws too.
/// Angles beyond 2*pi are kept as rotations (they wrap, as rotations do).
glm::dquat quatFromAxisAngle(const glm::dvec3& axis, double angle);
glm::quat quatFromAxisAngle(const glm::vec3& axis, float angle);

/// The axis-angle form of `q` (which need not be unit; it is normalised). The angle is in [0, pi]
/// (q and -q give the same result); the identity gives axis (1,0,0), angle 0, as OGRE writes it.
AxisAngle toAxisAngle(const glm::dquat& q);
AxisAngle toAxisAngle(const glm::quat& q);

/// The rotation angle, in radians in [0, pi], that turns orientation `a` into `b`: 2*acos|a.b|.
/// This is the distance used by R7.3 and D7.2. Inputs are normalised first.
double angleBetween(const glm::dquat& a, const glm::dquat& b);
float angleBetween(const glm::quat& a, const glm::quat& b);

/// Makes a key sequence sign-continuous (R7.8): every quaternion after the first is negated when
/// its dot product with the previous (already fixed) one is negative. Returns how many were flipped.
int makeHemisphereContinuous(std::vector<glm::quat>& keys);

/// Returns `q` or `-q`, whichever lies on the hemisphere of `reference` (dot >= 0) (R7.8 extension).
inline glm::quat onHemisphereOf(const glm::quat& reference, const glm::quat& q) {
  return glm::dot(reference, q) < 0.0f ? -q : q;
}

/// Normalised linear interpolation along the shortest path (b is moved onto a's hemisphere).
/// t = 0 gives a, t = 1 gives b (up to sign). At 90° and t = 0.25 it turns 21.6°, SLERP 22.5°.
glm::quat nlerp(const glm::quat& a, const glm::quat& b, float t);
glm::dquat nlerp(const glm::dquat& a, const glm::dquat& b, double t);

/// Spherical linear interpolation along the shortest path, with even angular speed. Stable near 0°
/// (falls back to NLERP when the quaternions are within ~1e-4 rad) and at 180° (after the hemisphere
/// flip the half-angle is at most 90°, so sin never vanishes).
glm::quat slerp(const glm::quat& a, const glm::quat& b, float t);
glm::dquat slerp(const glm::dquat& a, const glm::dquat& b, double t);

}  // namespace hanim
