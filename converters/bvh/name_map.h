// BVH joint names -> H-Anim 2.0 joint names (docs/bvh2hanim.md "Name maps"). Three built-in
// families, told apart automatically from the joint names, or a user's TSV file.
//
// Names are matched without case, without a namespace prefix (`mixamorig:LeftArm` is `LeftArm`)
// and without '_', '-', '.' and spaces. The trap of the families: `LeftShoulder` is the upper arm
// in the Biovision family (LeftCollar, LeftShoulder, LeftElbow, LeftWrist) and in the CMU captures
// written that way, and the clavicle in Mixamo's (LeftShoulder, LeftArm, LeftForeArm, LeftHand)
// and in the CMU captures written that way: a file whose LeftShoulder has a child LeftArm gets
// the clavicle meaning whatever its family.
#pragma once

#include "converters/bvh/bvh_file.h"

#include <map>
#include <string>
#include <vector>

namespace hanim::bvh {

struct NameMap {
  std::string family;  ///< "cmu", "mixamo", "biovision", or the TSV file's path
  /// Normalised BVH name (normaliseJointName) -> H-Anim 2.0 joint name.
  std::map<std::string, std::string> names;
  /// BVH unit in metres the family writes (CMU 0.056444, Mixamo 0.01); 0 = unknown (inferred).
  double unit = 0.0;

  /// The H-Anim name of a BVH joint of `file`, or "" when the map does not know it.
  std::string lookup(const BvhFile& file, int joint) const;
};

/// `mixamorig:Left_Arm` -> `leftarm`: the namespace prefix (up to the last ':') removed,
/// lower case, without '_', '-', '.' and spaces.
std::string normaliseJointName(const std::string& name);

/// The built-in map of a family: "cmu", "mixamo" or "biovision" (std::invalid_argument otherwise).
const NameMap& builtinNameMap(const std::string& family);

/// The family a file's joint names are written in: "mixamo" (a `mixamorig:` prefix, or
/// LeftUpLeg/LeftArm/LeftForeArm), "cmu" (LHipJoint, RHipJoint, lowerback), "biovision"
/// (LeftCollar, LeftElbow, LeftHip), or "" when none fits (every joint but the root then gets an
/// x_ name).
std::string detectFamily(const BvhFile& file);

/// A user's map: one `bvh_name<TAB>hanim_name` per line; '#' starts a comment line, blank lines
/// are skipped. Throws InputError [io] when unreadable, [bvh.map] at a line that has not two
/// fields, names a BVH joint twice, or names something that is not an H-Anim 2.0 joint.
NameMap readNameMapFile(const std::string& path);

}  // namespace hanim::bvh
