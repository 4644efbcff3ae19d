// The keys of an X3D clip as OGRE plays them: per joint, absolute bone-local poses (core/clip.h)
// at the merged key times of its rotation, translation and scale channels (docs/x3d2ogre.md
// "Clips"). X3D holds a channel's first value before its first key and its last value after its
// last key, so every track has a key at 0 and one at the clip length holding those values.
// Rotations are sampled with X3D's shortest-arc slerp, and where one rotation step exceeds
// `maxRotationStep` extra slerp keys are inserted, so OGRE's nlerp plays within ~2e-6 rad of X3D.
// Skinned humanoids are bound in the binding pose (bind_pose.h): each of their clips also holds,
// as a constant track, every joint whose default pose differs from the bind pose.
#pragma once

#include "converters/x3d/animation.h"
#include "converters/x3d2ogre/bind_pose.h"
#include "core/clip.h"

#include <vector>

namespace hanim::x3d {

/// The keys of one joint (index into Humanoid::joints), sorted by time; equal times are a step.
struct JointTrack {
  int joint = 0;
  std::vector<Key> keys;  ///< at least two: one at 0, one at the clip length (the default pose: one)
};

/// One clip's tracks, in joint order.
struct JointClip {
  float length = 0.0f;  ///< seconds, > 0
  std::vector<JointTrack> tracks;
};

/// The keys of `clip` on humanoid `h` with bind pose `bind`. `maxRotationStep` in radians (> 0).
JointClip buildClipKeys(const X3dClip& clip, const Humanoid& h, const BindPose& bind, double maxRotationStep);

/// Length of the default-pose clip, seconds: its one key holds whatever the time.
inline constexpr float kDefaultPoseLength = 1.0f;

/// The X3D default pose as a clip of one key per track (at time 0, length kDefaultPoseLength): a
/// track for every top-level bone and every bone whose default pose differs from its bind pose,
/// so that playing it shows a skinned humanoid as the file poses it (docs/x3d2ogre.md
/// "default_pose").
JointClip buildDefaultPose(const Humanoid& h, const BindPose& bind);

}  // namespace hanim::x3d
