#include "pha/clip_cache.h"

#include <set>

namespace hanim::pha {

BoundClipCache::BoundClipCache(const Skeleton& skeleton, RotationKeys keys)
    : skeleton_(skeleton), layout_(skeleton), keys_(keys) {}

const BoundClipCache::Entry& BoundClipCache::bind(const Clip& clip, std::shared_ptr<const void> owner) {
  auto it = bound_.find(&clip);
  if (it != bound_.end()) return it->second.entry;
  Slot s;
  s.entry.clip = std::make_shared<const BoundClip>(clip, skeleton_, layout_, &s.entry.report, keys_);
  s.owner = std::move(owner);
  return bound_.emplace(&clip, std::move(s)).first->second.entry;
}

size_t BoundClipCache::dropUnused() {
  // an owner is unused when every reference to it is one of this cache's slots
  std::map<const void*, long> held;
  for (const auto& [clip, slot] : bound_)
    if (slot.owner) ++held[slot.owner.get()];
  std::set<const void*> unused;
  for (const auto& [clip, slot] : bound_)
    if (slot.owner && slot.owner.use_count() == held[slot.owner.get()]) unused.insert(slot.owner.get());
  size_t dropped = 0;
  for (auto it = bound_.begin(); it != bound_.end();) {
    if (it->second.owner && unused.count(it->second.owner.get())) {
      it = bound_.erase(it);
      ++dropped;
    } else {
      ++it;
    }
  }
  return dropped;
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
