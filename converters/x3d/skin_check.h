// The skin checks both tools make (H-Anim 2.0 skinCoordIndex/skinCoordWeight, hanim.md §5): one
// function, one set of rule ids and thresholds (core/rules.h, "Skin"). hanim-validate judges the
// file (SkinUse::Validate); x3d2ogre says what it does about each problem (SkinUse::Convert) and
// takes the weights it returns.
//
// Findings: per joint, an index/weight count mismatch ("skin.count-mismatch"), indices outside
// skinCoord ("skin.index-range"), weights outside [0, 1] ("skin.weight-range"); per humanoid,
// indices without a skinCoord ("skin.no-coord"), vertices no joint moves ("skin.unreferenced")
// and vertices whose weights do not sum to 1 within 0.01 ("skin.weight-sum"). Per-vertex findings
// are summarised in one diagnostic (a broken skin would otherwise give thousands of lines).
#pragma once

#include "converters/x3d/scene.h"
#include "core/diagnostics.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hanim::x3d {

/// One joint's skin fields as written.
struct SkinJoint {
  std::string name;  ///< the joint's name, for messages
  std::string node;  ///< what Diagnostic::node names (DEF, else name)
  Place place;
  std::vector<int32_t> indices;  ///< skinCoordIndex
  std::vector<double> weights;   ///< skinCoordWeight
};

struct SkinInput {
  bool hasCoord = false;  ///< a skinCoord Coordinate exists
  size_t coordCount = 0;  ///< its points
  Place coordPlace;       ///< the Coordinate node
  std::string coordNode;  ///< its DEF
  Place humanoidPlace;    ///< the humanoid (for "skin.no-coord")
  std::string rootJoint;  ///< the joint unweighted vertices follow (Convert's message)
  std::vector<SkinJoint> joints;
};

enum class SkinUse {
  Validate,  ///< severities of the catalogue; messages say what to fix
  Convert,   ///< count mismatch, missing coord, bad weights are warnings; messages say what is done
};

/// Per skin vertex, the (joint, weight) pairs that move it: joint indexes SkinInput::joints,
/// weight > 0. An index without a weight counts with weight 1 for Convert (as Castle and X_ITE's
/// CPU path do) and not at all for Validate. Empty when there is no skinCoord.
using SkinWeights = std::vector<std::vector<std::pair<uint16_t, float>>>;

/// Checks the skin; findings go to `diags`.
SkinWeights checkSkin(const SkinInput& skin, SkinUse use, Diagnostics& diags);

}  // namespace hanim::x3d
