// The sample clip library: every clip, and the files that hold them (pha-spec R4.4 layout).
#pragma once

#include "samples/generator/body.h"
#include "samples/generator/clip_authoring.h"

#include <string>
#include <vector>

namespace hanim::samples {

/// The style of a walk (sizes for the 1.65 m clip skeleton).
struct WalkStyle {
  double stride = 1.12;           ///< metres per full cycle (two steps)
  double cycle = 1.10;            ///< seconds per full cycle; each half clip lasts cycle / 2
  double armSwing = 20.0;         ///< shoulder flexion amplitude, degrees (+ forward / - back)
  double elbow = 18.0;            ///< mean elbow flexion, degrees
  double pelvisYaw = 4.0;         ///< pelvis rotation amplitude, degrees
  double pelvisList = 3.5;        ///< pelvic obliquity amplitude, degrees
  double bob = 0.012;             ///< root bob amplitude, metres (peak to mean)
  double heelStrikePitch = 14.0;  ///< foot angle (toes up) at heel strike, degrees
  double toeOffPitch = 48.0;      ///< foot angle (heel up) at toe off, degrees
  double clearance = 0.03;        ///< extra ankle lift in mid swing, metres
  double stanceFraction = 0.62;   ///< share of the cycle a foot is on the ground (0.5..0.7 walks)
  double heelAhead = 0.215;       ///< heel ahead of the root at heel strike, metres
  double drop = 0.025;            ///< mean root lowering against the straight-legged default pose
};
WalkStyle normalWalk();
WalkStyle coolWalk();

/// The two halves of a walk cycle: `left_step` (the left foot swings, the right foot stands) then
/// `right_step`; the last pose of each is the first of the other.
std::vector<ClipDef> walkClips(const std::vector<JointDef>& joints, const BodyProportions& body, const WalkStyle& style,
                               int keysPerHalf);

/// A file of clips under the PHA root.
struct ClipFile {
  std::string path;   ///< relative to the PHA root, e.g. "feet_movements1/Steps.x3d"
  std::string title;  ///< the file's title (head meta and WorldInfo)
  std::vector<ClipDef> clips;
};

/// Every clip file of the library, authored on `joints` (the LOA2 clip skeleton of `body`).
std::vector<ClipFile> clipLibrary(const std::vector<JointDef>& joints, const BodyProportions& body);

}  // namespace hanim::samples
