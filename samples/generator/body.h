// Body proportions and the joint centres of the sample humanoids (pha-spec R3.1-R3.3).
//
// Frame: metres, +Y up, the humanoid faces +Z, +X is its left, origin on the ground between the
// feet. Centres follow anthropometric ratios of stature (Winter, "Biomechanics and Motor Control
// of Human Movement", segment lengths as fractions of height H: shoulder 0.818H, elbow 0.630H,
// wrist 0.485H, hip 0.530H, knee 0.285H, ankle 0.039H, foot length 0.152H, hand 0.108H).
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace hanim::samples {

/// The proportions of one figure. Fractions are of `height`; widths are half-widths (x of the
/// left joint; the right joint mirrors it).
struct BodyProportions {
  double height = 1.65;              ///< stature, metres, sole to the top of the head
  double hipHalfWidth = 0.055;       ///< hip joint centre x / height
  double hipHeight = 0.530;          ///< hip joint centre y / height
  double kneeHeight = 0.285;         ///< knee centre y / height
  double ankleHeight = 0.039;        ///< talocrural centre y / height
  double shoulderHalfWidth = 0.105;  ///< glenohumeral centre x / height
  double shoulderHeight = 0.818;
  double elbowHeight = 0.630;
  double wristHeight = 0.485;
  double footLength = 0.152;  ///< heel to toe tip / height
  double handLength = 0.108;  ///< wrist to middle fingertip / height
  /// Girths, as radii / height, for the skin and the segment shapes.
  double thighRadius = 0.042, calfRadius = 0.030, ankleRadius = 0.016;
  double upperArmRadius = 0.024, forearmRadius = 0.019, wristRadius = 0.013;
  double waistHalfWidth = 0.075, chestHalfWidth = 0.090, hipsHalfWidth = 0.100;
  double chestDepth = 0.060, waistDepth = 0.050, hipsDepth = 0.058;  ///< half-depths
  double headRadius = 0.058;                                         ///< half the head's width / height
};

/// The 1.65 m skinned LOA2 figure ("Mira") and the 1.85 m segmented LOA1 figure ("Tomas").
BodyProportions miraProportions();
BodyProportions tomasProportions();

/// A joint of a generated humanoid.
struct JointDef {
  std::string name;        ///< H-Anim 2.0 name
  int parent = -1;         ///< index into the same list; -1 for humanoid_root
  glm::dvec3 center{0.0};  ///< humanoid coordinates in the default pose, metres
};

/// A site (feature point) of a generated humanoid.
struct SiteDef {
  std::string name;          ///< Site name with its suffix (_tip or _pt)
  std::string segment;       ///< the segment that holds it (the segment of joint `joint`)
  int joint = -1;            ///< index of the joint whose segment holds it
  glm::dvec3 position{0.0};  ///< humanoid coordinates, default pose (written as translation)
};

/// Joints of a complete humanoid at `loa` (1 or 2: 18 or 71 joints), parents from
/// hanim::expectedParent(name, loa), parents listed before children (root first).
std::vector<JointDef> buildJoints(const BodyProportions& p, int loa);

/// Sites for the head top, the hands and the feet (the names valid at `loa`, see README).
std::vector<SiteDef> buildSites(const BodyProportions& p, const std::vector<JointDef>& joints, int loa);

/// Index of the joint named `name` in `joints`, or -1.
int findJoint(const std::vector<JointDef>& joints, const std::string& name);

/// Points on the sole of one foot in the default pose, for ground contact (clip authoring and
/// tests): under the heel, under the ball of the foot, under the toe tip. y = 0 for all three.
struct SolePoints {
  glm::dvec3 heel, ball, toe;
};
SolePoints solePoints(const BodyProportions& p, bool left);

}  // namespace hanim::samples
