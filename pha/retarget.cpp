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

}  // namespace hanim::pha
