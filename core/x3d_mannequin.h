// A mannequin for a humanoid without a skin: one simple shape per segment (a sphere at the joint,
// a cylinder to each child joint, a sphere at the end of each chain), sized by the joints' groups
// in the H-Anim tables, so that a browser shows the skeleton moving. Used by `pha bake --format
// x3d` for models without a mesh and by bvh2hanim.
#pragma once

#include "core/x3d_writer.h"

namespace hanim {

/// Segment shapes for every joint of the scene that has a segment, sized by `scale` (the height of
/// the highest joint / 1.6 m); a joint whose name is not a standard one is drawn as a hand joint
/// (thin). The Material is DEF'd (MannequinMaterial) in the first shape the writer writes (the
/// joints depth first, children in index order) and USEd by the others.
void addMannequinShapes(X3dHumanoidScene& scene, double scale);

}  // namespace hanim
