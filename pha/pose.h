// A pose: one local transform per bone of a skeleton, and the operations the blender needs on it.
#pragma once

#include "core/quaternion.h"
#include "core/skeleton.h"
#include "core/transform.h"

#include <cstdint>
#include <vector>

namespace hanim::pha {

/// Local transforms (relative to the parent), indexed like Skeleton::bones.
using Pose = std::vector<Transform>;

/// How rotations are interpolated and blended (R7.7, D7.7). Default NLERP.
enum class RotationInterpolation { Nlerp, Slerp };
/// How translations (and scales) between keys are interpolated (R7.7). Default Linear.
/// Spline is a Catmull-Rom (Hermite with finite-difference tangents over the key times);
/// blending between poses is always linear.
enum class TranslationInterpolation { Linear, Spline };

/// The interpolation combination the viewer cycles with key I (R11.3).
struct Interpolation {
  RotationInterpolation rotation = RotationInterpolation::Nlerp;
  TranslationInterpolation translation = TranslationInterpolation::Linear;
};

/// Blends one transform into another: `a` becomes (1-w)*a + w*b, rotations by weighted NLERP or
/// SLERP with `b` moved onto `a`'s hemisphere first (R7.8 extension, D7.7), translation and scale
/// linearly. `w` outside [0, 1] is not clamped (callers pass weights from pha/weight_function.h).
inline void blendInto(Transform& a, const Transform& b, float w, RotationInterpolation r) {
  a.translation += (b.translation - a.translation) * w;
  a.scale += (b.scale - a.scale) * w;
  a.rotation = r == RotationInterpolation::Slerp ? slerp(a.rotation, b.rotation, w) : nlerp(a.rotation, b.rotation, w);
}

/// The same for whole poses of equal size; `mask` (when not null) selects the bones to blend.
void blendPose(Pose& a, const Pose& b, float w, RotationInterpolation r, const std::vector<uint8_t>* mask = nullptr);

/// A skeleton prepared for fast forward kinematics: bones in parent-before-child order.
/// Build once per skeleton; localToModel() then allocates nothing.
class SkeletonLayout {
 public:
  SkeletonLayout() = default;
  /// Requires skeleton.validate() to pass (throws std::invalid_argument otherwise).
  explicit SkeletonLayout(const Skeleton& skeleton);

  size_t size() const { return order_.size(); }
  /// Writes model-space transforms of `local` (size() entries) into `model` (size() entries,
  /// may not alias `local`), composed as OGRE does (core/transform.h compose()).
  void localToModel(const Transform* local, Transform* model) const;

  /// The bone and all bones below it (R9 joint masks), as a 0/1 flag per bone.
  std::vector<uint8_t> subtree(int bone) const;

 private:
  std::vector<int> order_;   // parent before child
  std::vector<int> parent_;  // by bone index
};

}  // namespace hanim::pha
