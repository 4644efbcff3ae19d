#include "pha/pose.h"

#include <stdexcept>

namespace hanim::pha {

void blendPose(Pose& a, const Pose& b, float w, RotationInterpolation r, const std::vector<uint8_t>* mask) {
  const size_t n = a.size() < b.size() ? a.size() : b.size();
  for (size_t i = 0; i < n; ++i)
    if (!mask || (*mask)[i]) blendInto(a[i], b[i], w, r);
}

SkeletonLayout::SkeletonLayout(const Skeleton& skeleton) {
  const std::string problem = skeleton.validate();
  if (!problem.empty()) throw std::invalid_argument("invalid skeleton: " + problem);
  order_ = skeleton.order();
  parent_.resize(skeleton.bones.size());
  for (size_t i = 0; i < skeleton.bones.size(); ++i) parent_[i] = skeleton.bones[i].parent;
}

void SkeletonLayout::localToModel(const Transform* local, Transform* model) const {
  for (int b : order_) {
    const int p = parent_[size_t(b)];
    model[b] = p < 0 ? local[b] : compose(model[p], local[b]);
  }
}

std::vector<uint8_t> SkeletonLayout::subtree(int bone) const {
  std::vector<uint8_t> in(parent_.size(), 0);
  if (bone < 0 || size_t(bone) >= parent_.size()) return in;
  in[size_t(bone)] = 1;
  for (int b : order_) {  // parents come first, so one pass marks every descendant
    const int p = parent_[size_t(b)];
    if (p >= 0 && in[size_t(p)]) in[size_t(b)] = 1;
  }
  return in;
}

}  // namespace hanim::pha
