// Transition segments (pha-spec R7.2) and their automatic length (R7.3, D7.1-D7.4).
//
// The automatic length is the original thesis' method: the pose gap divided by the speed the two
// clips move at near the joint (compare Wang & Bodenheimer, "Computing the Duration of Motion
// Transitions", 2004, who fit the same idea to data).
#pragma once

#include "pha/pose.h"
#include "pha/sampler.h"

#include <vector>

namespace hanim::pha {

/// Tunables of R7.2/R7.3. Angles in radians, speeds in radians per second of playback time.
struct TransitionSettings {
  /// R7.3 Decision: a mean pose gap below this gives length 0 (default 0.5 degrees).
  double minGap = 0.5 * 3.14159265358979323846 / 180.0;
  /// R7.3 Decision: the mean speed (vA + vB) / 2 is raised to at least this (default 30 deg/s;
  /// must be > 0; configurable because slow programs, e.g. therapy, want longer transitions).
  double speedFloor = 30.0 * 3.14159265358979323846 / 180.0;
  /// R7.2: false (default) pairs every bone tracked in either clip, the missing side being the
  /// bind pose; true keeps the original behaviour: only bones tracked in both clips.
  bool pairOnly = false;
};

/// The bones a transition between `first` and `second` drives (D7.2): tracked in either clip, or
/// (pairOnly) in both. Sorted by bone index.
std::vector<int> pairedBones(const BoundClip& first, const BoundClip& second, bool pairOnly);

/// A two-key transition segment (R7.2): per paired bone, the first clip's last pose and the
/// second clip's first pose, the latter's rotation on the former's hemisphere (shortest turn).
struct TransitionSegment {
  std::vector<int> bones;       ///< paired bones (pose indices)
  std::vector<Transform> from;  ///< per paired bone: the first clip's last pose (after root motion)
  std::vector<Transform> to;    ///< per paired bone: the second clip's first pose (after root motion)

  /// Builds the segment from two whole poses (the blender fills the unpaired side with the bind
  /// pose, R7.2). Rotations of `to` are flipped onto `from`'s hemisphere (R7.8).
  static TransitionSegment between(const Pose& lastOfFirst, const Pose& firstOfSecond, std::vector<int> bones);

  /// Writes the segment's pose at progress `param` in [0, 1] (0 = from, 1 = to) into
  /// `pose[bone]` for the paired bones; translation linear, rotation NLERP or SLERP (R7.7).
  void sample(float param, RotationInterpolation r, Transform* pose) const;
};

/// D7.3: the mean angular speed of a track over its last (atEnd) or first three key intervals:
/// the sum of the interval angles (2 acos|q1.q2|) over their playback duration
/// (clip-time duration / rate). Fewer intervals with fewer keys; 0 with one key, without a track
/// (bone < 0 or not animated), or when the intervals take no time. Radians per second.
double trackSpeed(const BoundClip& clip, int bone, double rate, bool atEnd);

/// The figures behind one automatic length (R7.3), for the analyser and tests.
struct AutoLength {
  double seconds = 0.0;      ///< the length before R7.5 clamping, >= 0
  double meanGap = 0.0;      ///< delta: mean angle between the end poses over the paired bones, radians
  double maxGap = 0.0;       ///< the largest of those angles, radians
  double speedFirst = 0.0;   ///< vA, rad/s: mean of trackSpeed over the paired bones, first clip's end
  double speedSecond = 0.0;  ///< vB, rad/s, the second clip's start
  bool belowMinGap = false;  ///< delta < minGap: length 0
  bool floorUsed = false;    ///< (vA + vB) / 2 < speedFloor: the floor was used
};

/// R7.3: delta / ((vA + vB) / 2) with the 0.5 degree and speed-floor decisions. `segment` holds
/// the end poses as shown (D7.1: after root motion). `rateFirst`/`rateSecond` are the clips'
/// playback rates (R6.3). An empty bone set gives length 0.
AutoLength automaticLength(const TransitionSegment& segment, const BoundClip& first, double rateFirst,
                           const BoundClip& second, double rateSecond, const TransitionSettings& settings);

}  // namespace hanim::pha
