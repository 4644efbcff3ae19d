// Sampling a clip at any time, fast: a compact runtime clip bound to a skeleton by bone name
// (R11.1), keys in flat arrays per track, translation linear or Catmull-Rom, rotation NLERP or
// SLERP (R7.7), hemisphere continuity fixed once on load (R7.8). Sampling allocates nothing.
//
// Layout (docs/blending.md "Runtime data layout"): per track its key times and rotations; a
// translation and a scale per key only for tracks whose translation or scale change (R3.7: only
// the root translates), one of each for the others. The player samples four tracks at a time:
// the clip lists the groups of four slots of the skeleton's SoA layout (pha/pose.h) that it
// animates, and a SoaCursor per player keeps each lane's current key pair in SoA form, so a frame
// reads keys only for the tracks that entered a new key interval and interpolates four rotations
// with one SIMD NLERP. Rotation keys may be stored quantised (RotationKeys::Quantized).
#pragma once

#include "core/clip.h"
#include "core/skeleton.h"
#include "pha/pose.h"
#include "pha/soa_pose.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hanim::pha {

/// How a BoundClip stores its rotation keys.
enum class RotationKeys {
  /// 32-bit float quaternions, 16 bytes a key (default; bakes and the analyser use it).
  Exact,
  /// Each component rounded to a signed 16-bit fraction (q * 32767), 8 bytes a key. A key's
  /// rotation is then off by at most 0.0035 degrees and a sample between two keys (less than
  /// 180 degrees apart) by at most 0.005 degrees (docs/blending.md, tested).
  Quantized,
};

/// Per-instance state of BoundClip::referenceSample(): the key interval each track used last.
/// Any value is valid (a stale cursor only costs a binary search); reset() is never required.
struct SampleCursor {
  std::vector<uint32_t> interval;  ///< per track: index of the key that starts the last interval
};

class BoundClip;

/// The sampling cursor of one player for one clip at a time (the "sampling cache" of
/// ozz-animation): for every group of four slots the clip animates, the two keys each lane is
/// between, in SoA form, and the clip-time range in which they stay the right ones. A frame
/// fetches keys only for the lanes whose range it left. The state never affects the result (a
/// pose is a function of the clip time only); using the cursor with another clip rebinds it and
/// forgets the cached keys.
class SoaCursor {
 public:
  /// Binds to `clip` (null: none), forgetting every cached key pair.
  void bind(const BoundClip* clip);
  const BoundClip* clip() const { return clip_; }
  /// Reserves room so that binding to clips of at most `groups` animated groups and `tracks`
  /// tracks allocates nothing.
  void reserve(size_t groups, size_t tracks);

 private:
  friend class BoundClip;
  // One group of four lanes: valid while lo <= t < hi; the sample is nlerp(a, b, (t - t0) / span),
  // or `a` itself where `held` is set (before the first key, after the last, a single key, or a
  // slot without a track, where `a` is the bind rotation), as the scalar sampler returns the key.
  struct Group {
    float lo[4], hi[4], t0[4], span[4], held[4];
    float ax[4], ay[4], az[4], aw[4];
    float bx[4], by[4], bz[4], bw[4];
  };
  const BoundClip* clip_ = nullptr;
  std::vector<Group> groups_;       // by BoundClip animated group
  std::vector<uint32_t> interval_;  // per track: the key starting the interval last used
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
  /// Binds `clip` to `skeleton` (laid out by `layout`, built from the same skeleton). Tracks of
  /// unknown bones and empty tracks are skipped (listed in `report`); a second track for an
  /// already bound bone is skipped as well (listed as unknown). Keys are sorted by time (stable);
  /// key times outside [0, length] are kept (the end keys hold).
  BoundClip(const Clip& clip, const Skeleton& skeleton, const SkeletonLayout& layout, BindReport* report = nullptr,
            RotationKeys keys = RotationKeys::Exact);
  /// The same with a layout of its own (requires a valid skeleton, as SkeletonLayout does).
  BoundClip(const Clip& clip, const Skeleton& skeleton, BindReport* report = nullptr,
            RotationKeys keys = RotationKeys::Exact);

  const std::string& name() const { return name_; }
  /// Natural length in seconds (Clip::length); 0 for a default-constructed clip.
  float length() const { return length_; }
  size_t boneCount() const { return boneToTrack_.size(); }
  size_t trackCount() const { return tracks_.size(); }
  RotationKeys rotationKeys() const { return keys_; }
  /// The bone a track drives.
  int trackBone(size_t track) const { return tracks_[track].bone; }
  /// The track of a bone, or -1 when the clip does not animate it.
  int trackOf(int bone) const {
    return bone >= 0 && size_t(bone) < boneToTrack_.size() ? boneToTrack_[size_t(bone)] : -1;
  }
  size_t keyCount(size_t track) const { return tracks_[track].count; }
  float keyTime(size_t track, size_t key) const { return times_[tracks_[track].first + key]; }
  /// A key (a quantised rotation comes back normalised).
  Transform key(size_t track, size_t key) const;
  /// True when the track's translation or scale changes between its keys; the others store one
  /// translation and one scale (R3.7: clips rotate joints; only the root translates).
  bool translates(size_t track) const { return tracks_[track].translates; }
  /// Groups of four slots with at least one track (what a frame samples).
  size_t animatedGroups() const { return active_.size(); }

  /// A cursor for referenceSample() sized for this clip (all tracks at their first interval).
  SampleCursor makeCursor() const { return SampleCursor{std::vector<uint32_t>(tracks_.size(), 0)}; }

  /// Samples one track at clip time `t` (seconds; before the first key holds it, after the last
  /// key holds it). `cursor` may be null (binary search only).
  Transform sampleTrack(size_t track, float t, Interpolation interp, uint32_t* cursor = nullptr) const;

  /// The clip's pose at clip time `t` into `pose` (SkeletonLayout::groupCount() groups of the
  /// layout it was bound with): animated slots sampled, the others the skeleton's bind pose.
  /// Four tracks at a time (NLERP in SIMD; SLERP lane by lane); tracks that translate are sampled
  /// one at a time with sampleTrack(). Equal to referenceSample() up to rounding (tested).
  void sample(float t, Interpolation interp, SoaCursor& cursor, SoaPose& pose) const;

  /// The scalar reference of sample(): writes the sampled local transform of every animated bone
  /// into `pose[bone]` (`pose` has boneCount() entries), one track at a time; bones without a
  /// track are left untouched. The benchmark's in-run baseline and the tests' second path.
  void referenceSample(float t, Interpolation interp, SampleCursor& cursor, Transform* pose) const;

  /// D7.4: the pose at clip time 0 / at length() of one track (end keys held).
  Transform firstPose(size_t track) const { return sampleTrack(track, 0.0f, {}); }
  Transform lastPose(size_t track) const { return sampleTrack(track, length_, {}); }

 private:
  struct TrackRange {
    int bone;
    int slot;
    uint32_t first;    // index of the first key in times_ and the rotation keys
    uint32_t count;    // >= 1
    uint32_t tsFirst;  // index of the first translation/scale (count of them, or 1)
    bool translates;
    float afterFirst;  // the float after the first key time: t < afterFirst holds the first key
  };
  struct QuantizedKey {
    int16_t x, y, z, w;
  };
  struct AnimatedGroup {
    uint32_t group;    // the layout's group
    int32_t track[4];  // per lane, or -1
    int tracked;       // lanes with a track (bit per lane)
  };
  uint32_t findInterval(const TrackRange& tr, float t, uint32_t* cursor) const;
  glm::quat rawRotation(size_t key) const;  // as stored (quantised: not normalised)
  void refill(const AnimatedGroup& g, SoaCursor::Group& cache, int lanes, float t, SoaCursor& cursor) const;
  glm::quat heldRotation(size_t key) const;  // what key() returns

  std::string name_;
  float length_ = 0.0f;
  RotationKeys keys_ = RotationKeys::Exact;
  std::vector<TrackRange> tracks_;
  std::vector<int> boneToTrack_;
  std::vector<float> times_;
  std::vector<glm::quat> rotations_;     // RotationKeys::Exact
  std::vector<QuantizedKey> quantized_;  // RotationKeys::Quantized
  std::vector<glm::vec3> translations_;
  std::vector<glm::vec3> scales_;
  std::vector<AnimatedGroup> active_;
  std::vector<uint32_t> translating_;  // tracks that translate or scale
  SoaPose base_;                       // bind pose with the constant translations and scales
};

}  // namespace hanim::pha
