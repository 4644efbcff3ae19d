// A capture's humanoid (bvh_humanoid.h) moved onto another humanoid: bvh2hanim --model
// (docs/bvh2hanim.md "Retargeting"). The result is the model's skeleton (its joints, names and
// places) with the capture's clip re-expressed for it, so that PHA plays it on the model as it is
// (R3.7 then changes nothing: the clip's skeleton is the model's).
//
// - Bone directions: each joint of both turns so that its bone points where the capture's does
//   in every frame. A joint's bone runs from it to its child of the same group in the H-Anim
//   tables present in both (vt1 -> vc4, not the clavicle), else to the mean of its children
//   present in both (the wrist -> the fingers); a joint without such a child keeps its parent's
//   alignment, the root none. The alignment A (the shortest turn from the model's bone to the
//   capture's, in the default poses) gives the model joint the world rotation W_capture * A; its
//   local rotation is the parent's world rotation undone. A T-pose capture thus drives an I-pose
//   model: the arms are turned by the difference of the rest poses.
// - Joints the model lacks are dropped (a note each, [bvh.retarget]); joints the capture lacks
//   stay in the default pose relative to their parent (one note naming them).
// - The root's translation: along the ground scaled by the ratio of the legs' lengths (hip to knee
//   to ankle, both default poses; the ratio of the heights when either has no legs); up and down
//   so that the lowest of the foot joints both have (the "foot" group of the H-Anim tables) is above its
//   default-pose height by that ratio times the capture's, in every frame: a planted foot stays
//   on the ground whatever the difference of the rest poses (splayed or straight legs).
#pragma once

#include "converters/bvh/bvh_file.h"
#include "core/diagnostics.h"
#include "core/skeleton.h"
#include "core/x3d_writer.h"

#include <string>
#include <vector>

namespace hanim::bvh {

struct RetargetResult {
  X3dHumanoidScene scene;              ///< the model's joints with the retargeted clip
  double translationScale = 1.0;       ///< model leg length / capture leg length
  std::vector<std::string> dropped;    ///< capture joints the model lacks
  std::vector<std::string> untouched;  ///< model joints the capture lacks
};

/// `capture` as bvhToHumanoid made it (joints in the default pose with identity frames, one clip);
/// `model` any skeleton (its bind pose is its default pose; only the bones' places are used).
/// `clipsOnly`: no segment shapes (only the skeleton and the motion). Notes go to `diags` at
/// `file` (the capture), a dropped joint's at `places[joint]` (its BVH joint; empty = line 0).
/// Throws std::invalid_argument for a model without bones or a capture without a clip.
RetargetResult retargetOnto(const X3dHumanoidScene& capture, const Skeleton& model, const std::string& modelName,
                            bool clipsOnly, const std::string& file, Diagnostics& diags,
                            const std::vector<Place>& places = {});

}  // namespace hanim::bvh
