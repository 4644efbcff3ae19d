// Playing clips on a model of other proportions (pha-spec R3.7): a clip's keys are absolute local
// poses of the skeleton it was made on, and only the root translates. So on the model every other
// bone keeps the model's own bone offsets (a clip made on a shorter figure does not shrink it),
// the root's trajectory is moved by the difference of the two skeletons' root bind positions
// (pelvis height), and scales stay the model's. Used on every blended pose the suite shows or
// writes: the viewer, and bakes to OGRE, X3D and glTF.
#pragma once

#include "core/skeleton.h"
#include "core/transform.h"
#include "pha/pose.h"
#include "pha/soa_pose.h"
#include "pha/timeline.h"

#include <vector>

namespace hanim::pha {

class Retarget {
 public:
  /// For poses of `model` (bone order) blended from `timeline`'s clips; `rootBone` as
  /// Blender::rootBone() (-1: no root, nothing translates). The root offset comes from the first
  /// clip file whose skeleton has a bone of the root's name (none: no offset).
  Retarget(const Timeline& timeline, const Skeleton& model, int rootBone);

  /// Rewrites a local pose of the model in place (`count` bones; extra bones are left alone).
  void apply(Transform* local, size_t count) const;
  /// The same rewrite on a local pose of the model in `layout`'s SoA form (padding slots and
  /// bones past the model's are left alone).
  void apply(const SkeletonLayout& layout, SoaPose& local) const;

  int rootBone() const { return root_; }
  /// Model root bind translation minus the clips' root bind translation.
  glm::vec3 rootOffset() const { return rootOffset_; }

 private:
  std::vector<Transform> bind_;
  int root_ = -1;
  glm::vec3 rootOffset_{0.0f};
};

}  // namespace hanim::pha
