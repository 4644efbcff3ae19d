// The seamless skin of the LOA2 sample humanoid: an implicit body (round cones and ellipsoids
// attached to joints, smoothly joined where the skeleton joins them) turned into one closed
// triangle mesh by surface nets, with smooth skin weights from the distance to each body part.
#pragma once

#include "samples/generator/body.h"
#include "samples/generator/sample_x3d.h"

#include <vector>

namespace hanim::samples {

/// Builds the skin for `joints` (a complete LOA2 skeleton of `body`). Deterministic.
/// Vertices: a few thousand to ~20k; every vertex has 1..4 influences summing to 1.
SkinMesh buildSkin(const std::vector<JointDef>& joints, const BodyProportions& body);

}  // namespace hanim::samples
