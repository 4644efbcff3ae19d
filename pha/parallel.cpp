#include "pha/parallel.h"

#include <algorithm>

namespace hanim::pha {

std::vector<uint8_t> jointMask(const Skeleton& skeleton, const SkeletonLayout& layout,
                               const std::vector<std::string>& joints, std::vector<std::string>* missing) {
  if (joints.empty()) return std::vector<uint8_t>(skeleton.bones.size(), 1);
  std::vector<uint8_t> mask(skeleton.bones.size(), 0);
  for (const std::string& j : joints) {
    const int b = skeleton.find(j);
    if (b < 0) {
      if (missing) missing->push_back(j);
      continue;
    }
    const std::vector<uint8_t> sub = layout.subtree(b);
    for (size_t i = 0; i < mask.size(); ++i) mask[i] |= sub[i];
  }
  return mask;
}

void applyBranch(Transform* out, const Transform* branch, const std::vector<uint8_t>& mask, double weight,
                 RotationInterpolation r) {
  if (weight < 0.0) {
    for (size_t i = 0; i < mask.size(); ++i)
      if (mask[i]) out[i] = branch[i];
    return;
  }
  const float w = float(std::clamp(weight, 0.0, 1.0));
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) blendInto(out[i], branch[i], w, r);
}

}  // namespace hanim::pha
