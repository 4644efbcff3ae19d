#include "pha/retarget.h"

namespace hanim::pha {

Retarget::Retarget(const Timeline& timeline, const Skeleton& model, int rootBone)
    : bind_(model.bindLocal()), root_(rootBone) {
  if (root_ < 0 || size_t(root_) >= model.bones.size()) return;
  const std::string& name = model.bones[size_t(root_)].name;
  for (const ClipFile& f : timeline.files) {
    if (!f.data) continue;
    const int b = f.data->skeleton.find(name);
    if (b < 0) continue;
    rootOffset_ = bind_[size_t(root_)].translation - f.data->skeleton.bones[size_t(b)].bind.translation;
    break;
  }
}

void Retarget::apply(Transform* local, size_t count) const {
  for (size_t i = 0; i < count && i < bind_.size(); ++i) {
    if (int(i) != root_) local[i].translation = bind_[i].translation;
    local[i].scale = bind_[i].scale;
  }
  if (root_ >= 0 && size_t(root_) < count) local[size_t(root_)].translation += rootOffset_;
}

void Retarget::apply(const SkeletonLayout& layout, SoaPose& local) const {
  for (size_t s = 0; s < local.size() * 4; ++s) {
    const int b = layout.boneAt(s);
    if (b < 0 || size_t(b) >= bind_.size()) continue;
    SoaTransform& g = local[s / 4];
    const size_t k = s % 4;
    const Transform& bind = bind_[size_t(b)];
    if (b != root_) {
      g.tx[k] = bind.translation.x;
      g.ty[k] = bind.translation.y;
      g.tz[k] = bind.translation.z;
    } else {
      g.tx[k] += rootOffset_.x;
      g.ty[k] += rootOffset_.y;
      g.tz[k] += rootOffset_.z;
    }
    g.sx[k] = bind.scale.x;
    g.sy[k] = bind.scale.y;
    g.sz[k] = bind.scale.z;
  }
}

}  // namespace hanim::pha
