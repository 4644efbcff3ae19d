#include "pha/clip_cache.h"

namespace hanim::pha {

BoundClipCache::BoundClipCache(const Skeleton& skeleton, RotationKeys keys)
    : skeleton_(skeleton), layout_(skeleton), keys_(keys) {}

const BoundClipCache::Entry& BoundClipCache::bind(const Clip& clip, std::shared_ptr<const void> owner) {
  auto it = bound_.find(&clip);
  if (it != bound_.end()) return it->second;
  Entry e;
  e.clip = std::make_shared<const BoundClip>(clip, skeleton_, layout_, &e.report, keys_);
  if (owner) owners_.push_back(std::move(owner));
  return bound_.emplace(&clip, std::move(e)).first->second;
}

bool sameSkeleton(const Skeleton& a, const Skeleton& b) {
  if (a.bones.size() != b.bones.size()) return false;
  for (size_t i = 0; i < a.bones.size(); ++i) {
    const Bone &x = a.bones[i], &y = b.bones[i];
    if (x.name != y.name || x.parent != y.parent || !(x.bind == y.bind)) return false;
  }
  return true;
}

}  // namespace hanim::pha
