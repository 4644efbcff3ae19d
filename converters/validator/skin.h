// Skin checks (H-Anim 2.0 skinCoordIndex/skinCoordWeight, hanim.md §5); internal to the validator.
#pragma once

#include "converters/validator/figure.h"

#include <cstdint>
#include <vector>

namespace hanim::validate {

/// One joint's skin fields as written.
struct SkinJoint {
  int joint = -1;                ///< index in Figure::joints
  std::vector<int32_t> indices;  ///< skinCoordIndex
  std::vector<double> weights;   ///< skinCoordWeight
};

struct SkinInput {
  bool hasCoord = false;          ///< a skinCoord Coordinate exists
  size_t coordCount = 0;          ///< its points
  Where coordWhere;               ///< the Coordinate node (or the humanoid when none)
  std::string coordNode;          ///< its DEF
  std::vector<SkinJoint> joints;  ///< joints with skin fields, in skeleton order
};

/// Count mismatches, indices out of range, weights outside [0,1], per-vertex sums, unreferenced
/// vertices. Diagnostics per joint at the joint; per-vertex findings summarised at skinCoord.
void checkSkin(const Figure& f, const SkinInput& skin);

}  // namespace hanim::validate
