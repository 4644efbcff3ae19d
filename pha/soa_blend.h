// Blending SoA poses (pha/soa_pose.h) four joints at a time: blendInto() and the transition
// segment's interpolation (pha/transition.h) on groups of four slots, with a lane mask selecting
// the joints that take part. NLERP runs in SIMD with the operations in the order of the scalar
// code (core/quaternion.h nlerp: the second operand on the first's hemisphere, a + (b - a) w,
// glm::normalize); SLERP is computed lane by lane with core's slerp().
#pragma once

#include "pha/pose.h"
#include "pha/soa_pose.h"

#include <cstdint>
#include <vector>

namespace hanim::pha {

/// blendInto(a[l], b[l], w, r) for every lane l set in `lanes` (bit per lane, 0..15); the other
/// lanes of `a` are left as they are.
void blendGroup(SoaTransform& a, const SoaTransform& b, float w, int lanes, RotationInterpolation r);

/// A transition segment on one group (TransitionSegment::sample, then blendInto): on the lanes of
/// `lanes`, x = `from` blended towards `to` by `param`, then `a` blended towards x by `w`.
void blendTransitionGroup(SoaTransform& a, const SoaTransform& from, const SoaTransform& to, float param, float w,
                          int lanes, RotationInterpolation r);

/// Reusable memory of blendTransition() (grows to the largest transition, then allocates nothing).
struct BlendScratch {
  struct alignas(16) Row {
    float v[4];
  };
  SoaPose x;
  std::vector<Row> lengths;
};

/// blendTransitionGroup() on `count` groups: pose[groups[k]] with from[k], to[k] and lanes[k].
/// The same results, computed in stages over all the groups (the first blend's lerps, its
/// normalisations, the second blend's, ...), so that each stage is a run of independent SIMD work
/// instead of one long chain of dependent square roots and divisions per group.
void blendTransition(SoaPose& pose, const uint32_t* groups, const int* lanes, const SoaTransform* from,
                     const SoaTransform* to, size_t count, float param, float w, RotationInterpolation r,
                     BlendScratch& scratch);

/// `a[l]` = `b[l]` on the lanes of `lanes` (the overlap rule's "later branch wins", §9).
void copyLanes(SoaTransform& a, const SoaTransform& b, int lanes);

}  // namespace hanim::pha
