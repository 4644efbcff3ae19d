// What the skeleton stylesheet decided, read from its result tree (result_tree.h). The tree has
// the shape of an OGRE .skeleton.xml:
//
//   <skeleton blendmode="average|cumulative" h:humanoid="I">      the humanoid converted
//     <bones>
//       <bone id="0" name="NAME" h:joint="J">                     one per joint of that humanoid
//         <position x y z/> <rotation angle><axis x y z/></rotation> <scale x y z/>
//       </bone>                                                    (from h:bind-pose)
//     </bones>
//     <bonehierarchy><boneparent bone="B" parent="P"/>...</bonehierarchy>
//     <animations>
//       <animation name="NAME" length="L"><tracks><h:tracks clip="C"/></tracks></animation>
//     </animations>
//   </skeleton>
//
// The stylesheet decides the humanoid, the bone names and ids, the blend mode, which clips become
// animations and their names. The numbers are the converter's and are checked, not taken: each
// bone's bind pose must be its joint's (bind_pose.h), each length its clip's, and the hierarchy the
// joint tree; every joint must have exactly one bone. The tracks of an animation are written by
// the converter for every bone its clip moves, under the bones' names. Anything else is refused
// with an error [xslt] at the stylesheet line (nothing is written).
#pragma once

#include "converters/x3d/normalized_view.h"
#include "converters/x3d2ogre/result_tree.h"
#include "core/transform.h"

#include <string>
#include <vector>

namespace hanim::x3d {

/// What the check compares the tree with: per humanoid (h:index) its joints and clips.
struct SkeletonFacts {
  struct Humanoid {
    std::vector<int> parents;        ///< per joint: the parent joint, -1 at the top
    std::vector<Transform> bind;     ///< per joint: the bone's bind transform
    std::vector<std::string> names;  ///< per joint: its name (or DEF), for messages
    std::vector<float> clipLengths;  ///< per clip (h:clip index): seconds
  };
  std::vector<Humanoid> humanoids;
};

struct SkeletonMapping {
  size_t humanoid = 0;             ///< h:index of the humanoid converted
  bool cumulative = false;         ///< blendmode="cumulative"
  std::vector<std::string> bones;  ///< per bone id: its name
  std::vector<int> jointOfBone;    ///< per bone id: the joint (h:index)
  std::vector<int> boneOfJoint;    ///< per joint: the bone id
  struct Animation {
    size_t clip = 0;   ///< h:clip index of the humanoid
    std::string name;  ///< non-empty, unique
  };
  std::vector<Animation> animations;  ///< in the order the tree holds them
};

/// Reads and checks the tree (whose h:diagnostic elements are already taken out). Throws
/// InputError [xslt] at the stylesheet line of the first problem.
SkeletonMapping readSkeletonOutput(const ResultTree& tree, const SkeletonFacts& facts);

}  // namespace hanim::x3d
