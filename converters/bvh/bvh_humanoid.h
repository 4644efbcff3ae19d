// A BVH capture as an H-Anim 2.0 humanoid with its motion as one clip (docs/bvh2hanim.md), ready
// for core's X3D writer (core/x3d_writer.h).
//
// - Joints: named by the map (name_map.h); joints it does not know get `x_NAME` (punctuation as
//   '_'), a note each [bvh.unmapped]. The ROOT is always humanoid_root. Two joints the map gives
//   the same name: the second gets its x_ name, with a warning [bvh.unmapped].
// - Helper joints: a joint the map does not know, at its parent's place (OFFSET 0), without
//   position channels, whose rotations are 0 in every frame (CMU LHipJoint, lhand), is folded
//   away: its children and End Sites hang from its parent with their offsets; every position is
//   unchanged. A note each [bvh.fold].
// - End Sites become HAnimSites: `skull_vertex_tip` (head), `l_tarsal_distal_phalanx_2_tip`
//   (toes), `l_carpal_distal_phalanx_N_tip` (hand, finger N), else `x_JOINT_tip`.
// - Units: --units, else the family's (CMU 0.056444 m, Mixamo cm), else the one of m, cm, mm and
//   inches that makes the figure (rest pose, joints and End Sites) closest to 1.7 m tall; a note
//   says which [bvh.units].
// - Up: +Y. A capture whose rest pose is taller along Z than along Y is Z-up: turned by -90
//   degrees about X (Z becomes Y), with a note [bvh.up]. The figure stands on Y = 0 in frame 0
//   (its lowest joint or End Site), and so does the default pose (the rest pose, all channels 0):
//   the root's translation track carries the difference. A capture whose left joints lie at -X
//   faces -Z: turned by 180 degrees about Y (a note, [bvh.up]).
// - Sideways: when some left joint lies at x < -0.1 % of the height or some right joint at x > it
//   (R3.1), the figure is moved along X by the least amount that puts them all within half of that, with a note
//   [bvh.midline]. A joint the map names l_... or r_... still lying on the other side of the midline in the default
//   pose (beyond 0.1 % of the height, R3.1) gets its x_ name, with a warning [bvh.side].
// - Motion: one clip named `clipName`: key k at frame k (fraction k / (frames - 1), cycleInterval
//   (frames - 1) * frameTime; a single frame is held for one frame time). Every joint with rotation
//   channels gets an orientation track (BVH order: CHANNELS Zrotation Yrotation Xrotation is
//   Rz * Ry * Rx, degrees), every joint with position channels a translation track (the position
//   channels replace the OFFSET: translation = channels - OFFSET, turned and scaled).
#pragma once

#include "converters/bvh/bvh_file.h"
#include "converters/bvh/name_map.h"
#include "core/diagnostics.h"
#include "core/x3d_writer.h"

#include <glm/gtc/quaternion.hpp>

#include <string>
#include <vector>

namespace hanim::bvh {

enum class Units { Auto, Centimetres, Metres, Inches };

struct HumanoidOptions {
  /// The name map; nullptr = detect the family (detectFamily) and use its built-in map.
  const NameMap* map = nullptr;
  Units units = Units::Auto;
  std::string name;      ///< HAnimHumanoid name; "" = clipName
  std::string clipName;  ///< the clip (TimeSensor DEF); "" = "motion"
};

struct JointName {
  std::string bvh;    ///< as written in the file
  std::string hanim;  ///< its joint in the output (for a folded joint: the joint it was folded into)
  bool folded = false;
  bool mapped = false;  ///< the map knew it (false: an x_ name or folded)
};

struct HumanoidConversion {
  X3dHumanoidScene scene;
  std::string family;                 ///< the map used ("cmu", "mixamo", "biovision", a TSV path, "" = none)
  double scale = 1.0;                 ///< metres per file unit
  bool turned = false;                ///< a Z-up capture turned to Y-up
  bool facedBack = false;             ///< a capture facing -Z turned about Y to face +Z
  double height = 0.0;                ///< metres, rest pose
  std::vector<JointName> joints;      ///< one per BVH joint, in file order
  std::vector<std::string> unmapped;  ///< BVH joints the map does not know (x_ names and folded helpers)
  std::vector<Place> places;          ///< per scene joint: its BVH joint's place in the file
};

/// The humanoid; diagnostics (notes, warnings) go to `diags` with the file's places.
HumanoidConversion bvhToHumanoid(const BvhFile& file, const HumanoidOptions& options, Diagnostics& diags);

/// The rotation a joint's channels give in one frame (identity for a joint without rotation
/// channels), in the file's axes.
glm::dquat channelRotation(const BvhFile& file, int joint, int frame);
/// The joint's translation from its parent in one frame: the OFFSET with each position channel
/// in place of its axis; file units and axes.
glm::dvec3 channelTranslation(const BvhFile& file, int joint, int frame);

}  // namespace hanim::bvh
