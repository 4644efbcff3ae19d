// Animation clips of a humanoid, read from the X3D event graph: each TimeSensor whose
// fraction_changed reaches joint (or humanoid) rotation/translation/scale through
// OrientationInterpolator / PositionInterpolator (through ROUTEs in any spelling — `rotation`,
// `set_rotation`, `rotation_changed` — and through ProtoInstance IS/connect) is one clip; each
// H-Anim 2.0 HAnimMotion is one clip. Values are the X3D field values (absolute, not deltas);
// the mapping to OGRE bones is converters/x3d2ogre/conversion.h's job.
//
// HAnimMotion angle unit: DEGREES (decision; docs/x3d2ogre.md "HAnimMotion"). ISO/IEC 19774-2
// carries BVH MOTION data, BVH rotation channels are degrees, X_ITE (the one implementation)
// converts degrees to radians, and the Web3D example KoreanCharacterMotionAnnexD01Jin has
// rotation values such as -76.67 and 102.2, which as radians would be dozens of turns per frame.
#pragma once

#include "converters/x3d/humanoid.h"

#include <glm/gtc/quaternion.hpp>

#include <string>
#include <vector>

namespace hanim::x3d {

/// The animated fields of one joint (or of the humanoid itself) in one clip. Each channel is a
/// key list sorted by time (equal times = a step); an empty channel is not animated.
struct FieldTrack {
  int joint = -1;                     ///< index into Humanoid::joints; -1 = the humanoid node itself
  std::vector<double> rotationTimes;  ///< seconds from the clip start, in [0, length]
  std::vector<glm::dquat> rotations;  ///< unit quaternions of the rotation field values
  std::vector<double> translationTimes;
  std::vector<glm::dvec3> translations;  ///< translation field values (file units)
  std::vector<double> scaleTimes;
  std::vector<glm::dvec3> scales;
};

struct X3dClip {
  const Node* node = nullptr;      ///< the TimeSensor or HAnimMotion
  std::string name;                ///< TimeSensor DEF / HAnimMotion name, else DEF ("" when it has neither)
  double length = 1.0;             ///< seconds, > 0 (cycleInterval; HAnimMotion: (frames-1) * frameDuration)
  std::vector<FieldTrack> tracks;  ///< at most one per joint
  Place place;                     ///< the TimeSensor / HAnimMotion
  std::string source;              ///< "TimeSensor" or "HAnimMotion"
  /// The interpolators whose values are in `tracks` and the ScalarInterpolators (time warps) on
  /// their way from the TimeSensor, in document order (empty for an HAnimMotion).
  std::vector<const Node*> sources;
};

/// Any X3D interpolator (names ending in "Interpolator", and EaseInEaseOut): what clips are made
/// of, or what is named when it is not converted.
bool isInterpolatorNode(const Node& n);

/// The clips of each humanoid (indexed like `humanoids`), in document order of their TimeSensor or
/// HAnimMotion. A TimeSensor that drives joints of several humanoids gives each of them a clip; one
/// that reaches no joint gives none. A humanoid's HAnimMotions are those of its `motions` field,
/// or every HAnimMotion of the scene when that field is empty. Bad key data (key/keyValue length
/// mismatch, keys outside [0,1] or decreasing, zero rotation axes) is repaired with one warning per
/// interpolator. What is not converted is named: Scripts and other sensors (a note, or a warning
/// "x3d.lost" when they drive joint fields), interpolators of other types that drive joint fields
/// ("x3d.lost"), the one of two interpolators on one joint field that is not used
/// ("clip.conflict"), and TimeSensors and interpolators that drive no joint field or that no
/// TimeSensor drives (a note "x3d.unused"). Malformed numbers throw InputError.
std::vector<std::vector<X3dClip>> findClips(const Scene& scene, const std::vector<Humanoid>& humanoids,
                                            Diagnostics& diags);

}  // namespace hanim::x3d
