// Animation clips: per-bone tracks of absolute local poses.
#pragma once

#include "core/transform.h"

#include <string>
#include <string_view>
#include <vector>

namespace hanim {

class Skeleton;

/// One keyframe: the bone's *absolute* local pose (relative to its parent) at `time`.
/// (OGRE stores keys as deltas from the bind pose; the OGRE XML reader/writer converts.)
struct Key {
  float time = 0.0f;  ///< seconds from the clip's start, in [0, Clip::length]
  Transform pose;
};

/// The keys of one bone, sorted by time (equal times allowed: a step).
struct Track {
  std::string bone;  ///< bone name (clips attach to skeletons by name, pha-spec R11.1)
  std::vector<Key> keys;
};

/// A named animation.
struct Clip {
  std::string name;
  float length = 0.0f;  ///< seconds, > 0
  std::vector<Track> tracks;

  const Track* track(std::string_view bone) const;
};

/// Samples a track at time t: hold the first key before it and the last key after it; translation
/// and scale linear, rotation NLERP along the shortest path (OGRE's default interpolation).
/// `slerp` selects spherical rotation interpolation instead. A track without keys throws.
Transform sampleTrack(const Track& track, float t, bool slerp = false);

/// The local pose of every bone of `skeleton` at time t: bones with a track take the sampled
/// value, others keep their bind pose.
std::vector<Transform> samplePose(const Clip& clip, const Skeleton& skeleton, float t, bool slerp = false);

}  // namespace hanim
