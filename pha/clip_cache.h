// Clips bound once and shared by many players: a crowd whose figures each play their own program
// from one clip library binds every clip to the skeleton once (BlendSettings::clipCache), so the
// figures share the key data (and the caches of the CPU) instead of each holding a copy. The
// per-figure state is the Blender's: its timeline, transitions and sampling cursors.
#pragma once

#include "core/clip.h"
#include "core/skeleton.h"
#include "pha/pose.h"
#include "pha/sampler.h"

#include <map>
#include <memory>

namespace hanim::pha {

class BoundClipCache {
 public:
  /// Bindings to `skeleton` (which must pass validate()), with rotation keys stored as `keys`.
  explicit BoundClipCache(const Skeleton& skeleton, RotationKeys keys = RotationKeys::Exact);

  const Skeleton& skeleton() const { return skeleton_; }
  const SkeletonLayout& layout() const { return layout_; }
  RotationKeys rotationKeys() const { return keys_; }
  /// Distinct clips bound so far.
  size_t size() const { return bound_.size(); }

  struct Entry {
    std::shared_ptr<const BoundClip> clip;
    BoundClip::BindReport report;  ///< what binding dropped (BoundClip's constructor)
  };
  /// `clip` bound to the skeleton: bound on the first call for this Clip object, the same binding
  /// afterwards. `owner` is what keeps the Clip alive (a Timeline's ClipFile::data); the cache
  /// holds it, so the Clip's address cannot be reused by another clip while the cache exists.
  /// Not thread-safe; the bound clips are immutable and may be sampled from any thread.
  const Entry& bind(const Clip& clip, std::shared_ptr<const void> owner);
  /// Forgets the bindings of clips whose owner nothing but this cache holds any more (an edited
  /// clip file read again leaves its old version to the cache alone); returns how many. Clips
  /// bound without an owner are kept.
  size_t dropUnused();

 private:
  struct Slot {
    Entry entry;
    std::shared_ptr<const void> owner;
  };
  Skeleton skeleton_;
  SkeletonLayout layout_;
  RotationKeys keys_;
  std::map<const Clip*, Slot> bound_;
};

/// True when two skeletons have the same bones (names, parents, bind poses) in the same order.
bool sameSkeleton(const Skeleton& a, const Skeleton& b);

}  // namespace hanim::pha
