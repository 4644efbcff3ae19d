// A pose: one local transform per bone of a skeleton, and the operations the blender needs on it.
#pragma once

#include "core/quaternion.h"
#include "core/skeleton.h"
#include "core/transform.h"
#include "pha/soa_pose.h"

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

/// A skeleton prepared for fast forward kinematics: bones in parent-before-child order, and
/// placed in the slots of SoA poses (pha/soa_pose.h) so that four bones at a time can be composed.
/// Build once per skeleton; localToModel() then allocates nothing.
///
/// Slots: bone b lives in slot slotOf(b), lane slotOf(b) % 4 of group slotOf(b) / 4. Every bone's
/// parent lies in an earlier group, so a group's four bones are composed together once the
/// groups before it are done. The groups are filled by a list schedule: each takes up to four
/// bones whose parents are placed, those with the longest chain of descendants first; where the
/// hierarchy leaves fewer than four ready (a chain such as the spine) the rest of the group is
/// padding (identity). groupCount() is at least max(size() / 4, the number of bones on the
/// longest root-to-leaf chain): 22 groups for the 71 joints of H-Anim LOA 2 (16 on its longest
/// chain), 39 for the 146 of LOA 4 (28).
class SkeletonLayout {
 public:
  SkeletonLayout() = default;
  /// Requires skeleton.validate() to pass (throws std::invalid_argument otherwise).
  explicit SkeletonLayout(const Skeleton& skeleton);

  size_t size() const { return order_.size(); }
  /// Writes model-space transforms of `local` (size() entries) into `model` (size() entries,
  /// may not alias `local`), composed as OGRE does (core/transform.h compose()), one bone at a
  /// time. The scalar reference of the SoA localToModel() below; the analyser uses it too.
  void localToModel(const Transform* local, Transform* model) const;

  /// The bone and all bones below it (R9 joint masks), as a 0/1 flag per bone.
  std::vector<uint8_t> subtree(int bone) const;

  /// SoA groups of a pose of this skeleton.
  size_t groupCount() const { return groupParents_.size(); }
  /// The slot of a bone (0 <= bone < size()).
  int slotOf(int bone) const { return slotOfBone_[size_t(bone)]; }
  /// The bone in a slot (0 <= slot < 4 * groupCount()), or -1 for padding.
  int boneAt(size_t slot) const { return boneOfSlot_[slot]; }
  /// The SoA form of `pose` (size() transforms by bone) in groupCount() groups; padding slots
  /// hold the identity. `out` is resized.
  void toSoa(const Transform* pose, SoaPose& out) const;
  /// The transforms by bone of an SoA pose (size() entries written).
  void fromSoa(const SoaPose& pose, Transform* out) const;
  /// Model-space transforms of `local` into `model` (both groupCount() groups, not aliased),
  /// composed as compose() does, four bones at a time with the operations in compose()'s order
  /// (so the results equal the scalar localToModel()'s).
  void localToModel(const SoaPose& local, SoaPose& model) const;

 private:
  std::vector<int> order_;   // parent before child
  std::vector<int> parent_;  // by bone index
  std::vector<int> slotOfBone_, boneOfSlot_;
  struct GroupParents {
    uint32_t offset[4];  // float offset of each lane's parent in the model pose (0 for roots)
    int roots;           // lanes that are roots or padding (bit per lane): model = local
  };
  std::vector<GroupParents> groupParents_;
};

}  // namespace hanim::pha
