// The format-neutral view of one humanoid that the name, hierarchy, LOA and pose checks work on.
// Built from an X3D HAnimHumanoid (validator_x3d.cpp) or an OGRE skeleton (validator_ogre.cpp);
// internal to the validator.
#pragma once

#include "converters/validator/validator.h"
#include "core/rules.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace hanim::validate {

/// Where a finding points (line/column 1-based, 0 = unknown).
struct Where {
  int line = 0;
  int column = 0;
};

struct FigureJoint {
  std::string name;      ///< `name` as written ("" when missing)
  std::string standard;  ///< the 2.0 name: the name itself, its alias target, or "" (non-standard)
  std::string def;       ///< DEF ("" when none; OGRE: the DEF an x3d2ogre `unnamed_DEF` bone keeps)
  /// OGRE: the bone name when it is one of x3d2ogre's markers for a defect of the source
  /// (`unnamed_...` for a joint without a name, `NAME_2` for a repeated name); else "".
  std::string placeholder;
  int parent = -1;  ///< index of the parent joint in Figure::joints; -1 for a top joint
  Where where;
  bool hasCenter = false;           ///< X3D: center written (not a default); OGRE: always true
  glm::dvec3 center{0.0};           ///< X3D: the center field as written (file units)
  glm::dvec3 position{0.0};         ///< rest-pose pivot in humanoid space, metres as authored times
                                    ///< the humanoid's own scale (X3D: through the full Transform stack)
  double restAngle = 0.0;           ///< radians of the rest rotation (0 = identity)
  glm::dvec3 restTranslation{0.0};  ///< X3D translation field; OGRE: unused (bind offsets are expected)
  bool checkTranslation = true;     ///< false for OGRE bones
  glm::dvec3 restScale{1.0};
};

/// A Site (X3D only): for the name, ground and side checks.
struct FigureSite {
  std::string name;
  Where where;
  std::string node;          ///< DEF or name
  int joint = -1;            ///< the joint it moves with (-1: top level)
  glm::dvec3 position{0.0};  ///< humanoid space, as FigureJoint::position
};

/// A Segment (X3D only).
struct FigureSegment {
  std::string name;
  Where where;
  std::string node;  ///< DEF or name
  int joint = -1;    ///< the joint it is in (-1: not in a joint)
  /// The axis-aligned bounds of its shapes' points (coordinates, primitive extents) in humanoid
  /// space, default pose; `hasGeometry` false when it has no shape with points.
  bool hasGeometry = false;
  glm::dvec3 lo{0.0}, hi{0.0};
};

struct Figure {
  bool ogre = false;
  Where where;  ///< the HAnimHumanoid element (OGRE: the <skeleton> element)
  std::vector<FigureJoint> joints;
  std::vector<FigureSite> sites;
  std::vector<FigureSegment> segments;
  HumanoidReport* report = nullptr;  ///< where diagnostics go (file name taken from it)

  /// Adds a diagnostic with the rule's catalogued severity.
  Diagnostic& emit(const char* ruleId, Where where, std::string message, std::string node = {},
                   std::string suggestion = {}) const;
  /// DEF, else name: what a diagnostic's "node" names.
  static std::string nodeOf(const FigureJoint& j) {
    return !j.placeholder.empty() ? j.placeholder : j.def.empty() ? j.name : j.def;
  }
};

// Checks on a figure (each in its own file).
void checkJointNames(const Figure& f);                                                   ///< validator_names.cpp
void checkHierarchy(const Figure& f);                                                    ///< validator_hierarchy.cpp
void checkLoa(const Figure& f, std::optional<int> declared, std::optional<int> forced);  ///< validator_loa.cpp
void checkPose(const Figure& f);                                                         ///< validator_pose.cpp
/// Segment and site names, duplicates, segment placement (X3D only).
void checkSegmentsAndSites(const Figure& f);  ///< validator_parts.cpp
/// The 2.0 name of a 1.x segment name, "" when `name` is none (validator_parts.cpp).
std::string segmentAlias(const std::string& name);
/// DEF = common prefix + name (R3.4); X3D only. `oneHumanoid`: the file holds a single humanoid.
void checkDefs(const Figure& f, bool oneHumanoid);  ///< validator_defs.cpp
/// The DEF prefix most joints use (DEF = prefix + name), "" if none has one.
std::string commonDefPrefix(const Figure& f);
/// DEF minus the trailing name, "" when the DEF does not end with the name.
std::string defPrefix(const std::string& def, const std::string& name);
/// The highest LOA whose joints are all present (by standard name); -1 without humanoid_root.
int completeLoa(const Figure& f);

/// The standard joint name closest to `name` (case-insensitive edit distance, at most a quarter
/// of the name's length, and at least 1 edit allowed), preferring names `f` does not use; "" if none.
std::string nearestStandardJoint(const std::string& name, const Figure* f);

}  // namespace hanim::validate
