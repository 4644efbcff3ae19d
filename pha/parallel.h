// Parallel composition (pha-spec §9, Extension): joint masks of branches and the overlap rule.
// The chains the branches play are built by pha/blender.cpp; this file holds the per-joint rules.
#pragma once

#include "core/skeleton.h"
#include "core/transform.h"
#include "pha/pose.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hanim::pha {

/// A branch's joint mask: every named joint and every joint below it (§9), one flag per bone of
/// `skeleton`. An empty list means all joints. Names the skeleton lacks are returned in
/// `missing` (when given) and ignored; a list of only missing names drives nothing.
std::vector<uint8_t> jointMask(const Skeleton& skeleton, const SkeletonLayout& layout,
                               const std::vector<std::string>& joints, std::vector<std::string>* missing = nullptr);

/// The overlap rule (§9): writes the branch pose into `out` on the masked bones. Without a
/// weight (weight < 0) the branch overwrites what earlier branches wrote (the later branch wins);
/// with a weight w (clamped to [0, 1]) it blends over them: out = blend(out, branch, w).
void applyBranch(Transform* out, const Transform* branch, const std::vector<uint8_t>& mask, double weight,
                 RotationInterpolation r);

}  // namespace hanim::pha
