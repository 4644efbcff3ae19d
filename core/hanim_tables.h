// The H-Anim 2.0 standard tables (ISO/IEC 19774-1:2019): 146 joints, their segments, LOA,
// parents at each LOA, 1.x aliases; 118 feature points (sites). Data in hanim_joints.inc /
// hanim_sites.inc, generated from ../shared/data/*.tsv by scripts/gen_hanim_tables.py.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hanim {

struct JointInfo {
  const char* name;              ///< H-Anim 2.0 joint name
  const char* parent;            ///< parent in the full LOA-4 tree ("" for humanoid_root)
  const char* segment;           ///< segment the joint moves
  int loaMin;                    ///< lowest LOA (0..4) that contains the joint
  const char* group;             ///< root, pelvis, leg, foot, spine, head, face, arm, hand
  const char* hanim1Name;        ///< H-Anim 1.x name when different, else ""
  const char* hanim1Segment;     ///< 1.x segment name when different, else ""
  const char* parentAtLoa[3];    ///< parent when built to exactly LOA 1, 2, 3 ("" = not in that LOA)
  const char* loa123FigureName;  ///< unnumbered name in the LOA 1-3 figures (foot ray 2), else ""
  struct {
    glm::dvec3 value;
    bool present;
  } defaultCenter;  ///< X3DUOM's suggested centre (informative)
};

struct SiteInfo {
  const char* name;  ///< feature point name (a Site adds _tip, _view or _pt)
  const char* parentSegment;
  const char* parentJoint;
  int loaMin;
  const char* aliases;  ///< comma separated (1.x, CAESAR names)
  struct {
    glm::dvec3 value;
    bool present;
  } defaultLocation;
};

/// All 146 joints in the order of the standard tables.
const std::vector<JointInfo>& standardJoints();
/// All 118 feature points.
const std::vector<SiteInfo>& standardSites();

/// The joint named `name` (an exact, case-sensitive 2.0 name), or nullptr.
const JointInfo* findJoint(std::string_view name);
/// The feature point named `name` (with or without a _tip/_view/_pt suffix), or nullptr.
const SiteInfo* findSite(std::string_view name);

bool isStandardJoint(std::string_view name);

/// The lowest LOA containing the joint, or -1 for a non-standard name.
int jointLoa(std::string_view name);

/// The joints of a complete humanoid at `loa` (0..4): 1/18/71/94/146.
std::vector<const JointInfo*> jointsAtLoa(int loa);

/// The LOA a humanoid with these joint names claims: the highest LOA whose joints are all present,
/// or -1 when a standard joint lies above it (a humanoid between LOAs).
int claimedLoa(const std::vector<std::string>& jointNames);

/// The expected parent of a standard joint when the humanoid is built to `loa` (1..4): the nearest
/// ancestor in the LOA-4 tree present at that LOA. "" for humanoid_root; nullopt when the joint is
/// not standard or not part of that LOA.
std::optional<std::string> expectedParent(std::string_view joint, int loa);

/// Why a name is an alias.
enum class AliasKind {
  Hanim1,        ///< an H-Anim 1.x / 200x joint name (l_ankle, HumanoidRoot, l_index1 ...)
  Loa123Figure,  ///< an unnumbered foot name of the LOA 1-3 figures (l_metatarsophalangeal ...)
  DigitOne,      ///< v1N written with a digit one for vlN
  Spelling,      ///< another spelling listed by X3DUOM/Schematron (l_calcaneuscuboid, SIJ ...)
};

struct Alias {
  std::string standard;  ///< the 2.0 name
  AliasKind kind;
};

/// The 2.0 name of a known joint alias, or nullopt (also for names that are already 2.0 names).
std::optional<Alias> jointAlias(std::string_view name);

/// A joint name with a DEF-style prefix written into it (`sarge_HumanoidRoot`, `hanim_l_hip`: the
/// DEF convention of hanim.md §2.4 carried into the name, as older exporters do).
struct PrefixedName {
  std::string prefix;    ///< up to and including its last '_' ("sarge_")
  std::string plain;     ///< the name after it, a 2.0 name or a known alias ("HumanoidRoot")
  std::string standard;  ///< the 2.0 name of `plain` ("humanoid_root")
};

/// The prefix and plain name of a joint name that is neither a 2.0 name nor a known alias but
/// whose part after some '_' is one (the longest such part; the non-standard marker "x_" is not a
/// prefix). nullopt otherwise.
std::optional<PrefixedName> prefixedJointName(std::string_view name);

/// The 2.0 name for any joint name: itself if standard, its alias target if known, the 2.0 name of
/// its plain part if it carries a DEF-style prefix (prefixedJointName), else nullopt.
std::optional<std::string> standardJointName(std::string_view name);

}  // namespace hanim
