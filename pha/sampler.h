// Sampling a clip at any time, fast: a compact runtime clip bound to a skeleton by bone name
// (R11.1), keys in flat arrays, a per-track cursor for forward playback with a binary search
// fallback, translation linear or Catmull-Rom, rotation NLERP or SLERP (R7.7), hemisphere
// continuity fixed once on load (R7.8). Sampling allocates nothing.
#pragma once

#include "core/clip.h"
#include "core/skeleton.h"
#include "pha/pose.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hanim::pha {

/// Per-instance playback state of a BoundClip: the key interval each track used last.
/// Any value is valid (a stale cursor only costs a binary search); reset() is never required.
struct SampleCursor {
  std::vector<uint32_t> interval;  ///< per track: index of the key that starts the last interval
};

/// A clip attached to one skeleton. Immutable after construction; share it between instances.
class BoundClip {
 public:
  /// What binding dropped (R11.1: clips attach by bone name; the rest is reported, not fatal).
  struct BindReport {
    std::vector<std::string> unknownBones;  ///< tracks naming a bone the skeleton lacks
    std::vector<std::string> emptyTracks;   ///< tracks with no keys
    int flippedKeys = 0;                    ///< keys negated by the R7.8 hemisphere fix
  };

  BoundClip() = default;
  /// Binds `clip` to `skeleton`. Tracks of unknown bones and empty tracks are skipped (listed in
  /// `report`); a second track for an already bound bone is skipped as well (listed as unknown).
  /// Keys are sorted by time (stable); key times outside [0, length] are kept (the end keys hold).
  BoundClip(const Clip& clip, const Skeleton& skeleton, BindReport* report = nullptr);

  const std::string& name() const { return name_; }
  /// Natural length in seconds (Clip::length); 0 for a default-constructed clip.
  float length() const { return length_; }
  size_t boneCount() const { return boneToTrack_.size(); }
  size_t trackCount() const { return tracks_.size(); }
  /// The bone a track drives.
  int trackBone(size_t track) const { return tracks_[track].bone; }
  /// The track of a bone, or -1 when the clip does not animate it.
  int trackOf(int bone) const {
    return bone >= 0 && size_t(bone) < boneToTrack_.size() ? boneToTrack_[size_t(bone)] : -1;
  }
  size_t keyCount(size_t track) const { return tracks_[track].count; }
  float keyTime(size_t track, size_t key) const { return times_[tracks_[track].first + key]; }
  Transform key(size_t track, size_t key) const;

  /// A cursor sized for this clip (all tracks at their first interval).
  SampleCursor makeCursor() const { return SampleCursor{std::vector<uint32_t>(tracks_.size(), 0)}; }

  /// Samples one track at clip time `t` (seconds; before the first key holds it, after the last
  /// key holds it). `cursor` may be null (binary search only).
  Transform sampleTrack(size_t track, float t, Interpolation interp, uint32_t* cursor = nullptr) const;

  /// Writes the sampled local transform of every animated bone into `pose[bone]` (`pose` has
  /// boneCount() entries); bones without a track are left untouched. `cursor` from makeCursor().
  void sample(float t, Interpolation interp, SampleCursor& cursor, Transform* pose) const;

  /// D7.4: the pose at clip time 0 / at length() of one track (end keys held).
  Transform firstPose(size_t track) const { return sampleTrack(track, 0.0f, {}); }
  Transform lastPose(size_t track) const { return sampleTrack(track, length_, {}); }

 private:
  struct TrackRange {
    int bone;
    uint32_t first;  // index of the first key in the flat arrays
    uint32_t count;  // >= 1
  };
  uint32_t findInterval(const TrackRange& tr, float t, uint32_t* cursor) const;

  std::string name_;
  float length_ = 0.0f;
  std::vector<TrackRange> tracks_;
  std::vector<int> boneToTrack_;
  std::vector<float> times_;
  std::vector<glm::vec3> translations_;
  std::vector<glm::quat> rotations_;
  std::vector<glm::vec3> scales_;
};

}  // namespace hanim::pha
