// Skinning matrices from a model-space SoA pose (pha/soa_pose.h), four bones at a time, written
// straight into a uniform buffer: one column-major 4x4 float matrix per bone (glm::mat4's layout,
// what glUniformMatrix4fv takes untransposed).
//
// A bone's matrix carries its model-space bind pose to its model-space pose (OGRE's skinning,
// ogre-xml.md §5.7): with R = Rpose * Rbind^-1 and S = Spose / Sbind,
//   M = [ R diag(S) | Ppose - R diag(S) Pbind ],
// the rotation matrix built as glm::mat4_cast builds it. The viewer's CPU path
// (viewer/cpu_skinning.h skinningPalette) computes the same one bone at a time.
#pragma once

#include "core/skeleton.h"
#include "pha/pose.h"
#include "pha/soa_pose.h"

#include <glm/glm.hpp>

#include <vector>

namespace hanim::pha {

class SkinningMatrices {
 public:
  SkinningMatrices() = default;
  /// Prepares the inverse bind pose of `skeleton` (model space), laid out by `layout` (built
  /// from the same skeleton).
  SkinningMatrices(const SkeletonLayout& layout, const Skeleton& skeleton);

  /// Bones (= matrices written).
  size_t size() const { return bones_; }
  /// Writes size() matrices, by bone index, for the model-space pose `model` (groupCount()
  /// groups of the layout) into `out`.
  void write(const SoaPose& model, glm::mat4* out) const;

 private:
  size_t bones_ = 0;
  std::vector<int> boneOfSlot_;
  SoaPose bind_;  // per slot: glm::inverse of the model-space bind rotation, its translation and scale
};

}  // namespace hanim::pha
