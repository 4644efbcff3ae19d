// The skeleton of a humanoid: bones with their bind (rest) pose relative to the parent.
#pragma once

#include "core/transform.h"

#include <string>
#include <string_view>
#include <vector>

namespace hanim {

/// One bone. In a converted H-Anim humanoid a bone is a joint; its bind position is the joint
/// centre relative to the parent's centre (hanim.md §4.5).
struct Bone {
  std::string name;  ///< unique within the skeleton; H-Anim 2.0 name for a standard joint
  int parent = -1;   ///< index of the parent bone in Skeleton::bones; -1 for a root
  Transform bind;    ///< bind pose relative to the parent (OGRE <position>/<rotation>/<scale>)
};

/// Bones indexed 0..N-1 (the index is the OGRE bone id / handle). Parents may come after their
/// children in the list; order() gives an order in which every parent precedes its children.
class Skeleton {
 public:
  std::vector<Bone> bones;

  /// Index of the bone named `name`, or -1.
  int find(std::string_view name) const;

  /// Checks the structure: unique non-empty names, parent indices in range, no cycles.
  /// Returns an empty string when valid, otherwise a message naming the first problem.
  std::string validate() const;

  /// Bone indices with every parent before its children (roots first, stable by index).
  /// Requires validate() to pass.
  std::vector<int> order() const;

  /// Model-space bind transforms, one per bone (forward kinematics of the bind pose).
  std::vector<Transform> bindModel() const;

  /// Forward kinematics: model-space transforms from one local transform per bone.
  std::vector<Transform> toModel(const std::vector<Transform>& local) const;

  /// The bind pose as local transforms (one per bone).
  std::vector<Transform> bindLocal() const;
};

}  // namespace hanim
