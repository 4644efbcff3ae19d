#include "converters/validator/rules.h"

#include <stdexcept>
#include <string>

namespace hanim::validate {

namespace {
constexpr Severity E = Severity::Error;
constexpr Severity W = Severity::Warning;
constexpr Severity N = Severity::Note;
}  // namespace

const std::vector<Rule>& rules() {
  static const std::vector<Rule> table = {
      // Input
      {"io", E, "architecture.md §4", "the file cannot be read (exit status 2)"},
      {"xml", E, "architecture.md §4", "the file is not well-formed XML"},
      {"input.kind", E, "project", "the file is neither X3D (XML encoding) nor an OGRE .skeleton.xml"},
      {"input.invalid", E, "project", "a value the validator cannot read (bad number, broken OGRE skeleton)"},
      {"humanoid.missing", E, "project", "an X3D file without any HAnimHumanoid"},
      {"humanoid.name", E, "H-Anim 2.0 HAnimHumanoid.name / Schematron requiredName", "the humanoid has no name"},
      {"humanoid.nested", E, "Schematron (HAnimHumanoid)", "an HAnimHumanoid inside another one"},
      // Names
      {"name.missing", E, "H-Anim 2.0 §4.9 / Schematron requiredName", "a Joint/Segment/Site without a name"},
      {"name.whitespace", W, "Schematron hanimDEFtests (names are NMTOKENs)", "a name containing white space"},
      {"name.alias", W, "H-Anim 2.0 / X3DUOM aliases, hanim.md §2.4", "a 1.x or other known alias of a 2.0 joint name"},
      {"name.nonstandard", W, "R3.5", "a joint name that is not a 2.0 name and lacks the x_ marker"},
      {"name.duplicate", E, "H-Anim 2.0 (name identifies the joint)",
       "two joints (or segments, sites) of one humanoid with one name"},
      {"name.side", E, "R3.1 / R3.4", "a joint whose l_/r_ name contradicts the side its DEF names"},
      {"segment.name", W, "H-Anim 2.0 segment names / Schematron", "a segment name that is not a 2.0 segment name"},
      {"segment.parent", W, "H-Anim 2.0 §1.3 (joint -> segment)",
       "a standard segment under a joint that does not move it"},
      {"site.name", N, "Schematron (HAnimSite, info)", "a site whose feature point is not in the 2.0 table"},
      {"site.suffix", E, "Schematron (HAnimSite)", "a site name without the _tip, _view or _pt suffix"},
      // DEF convention
      {"def.missing", W, "R3.4", "a joint without DEF (ROUTEs cannot reach it)"},
      {"def.name", E, "R3.4 / Schematron hanimDEFtests", "a DEF that is not <prefix><name>"},
      {"def.other-joint", E, "R3.4", "a DEF that names a different standard joint than the name field"},
      {"def.prefix", W, "R3.4", "a joint DEF prefix that differs from the humanoid's common prefix"},
      {"def.hanim", N, "R3.4", "one humanoid in the file but its joint DEF prefix is not hanim_"},
      // Hierarchy
      {"hierarchy.root", E, "H-Anim 2.0 §4.9 (one humanoid_root)",
       "the skeleton does not start with one humanoid_root joint"},
      {"hierarchy.parent", E, "H-Anim 2.0 §4.9.6 figures, R3.4",
       "a standard joint whose nearest standard ancestor is not its standard parent"},
      {"hierarchy.inserted", E, "R3.5", "a non-standard joint inserted inside a chain of standard joints"},
      {"hierarchy.joint-in-segment", E, "H-Anim 2.0 / Schematron (HAnimSegment)", "a joint inside a segment"},
      {"hierarchy.segment-in-segment", E, "H-Anim 2.0 / Schematron (HAnimSegment)", "a segment inside a segment"},
      {"hierarchy.segment-parent", E, "Schematron (HAnimSegment)", "a segment that is not inside a joint"},
      {"hierarchy.child", E, "Schematron (HAnimJoint)",
       "a joint child that is not a Joint, Segment, Site or Displacer"},
      {"hierarchy.use", E, "Schematron hanimDEFtests", "a USE of a joint inside the skeleton (a joint in two places)"},
      // LOA
      {"loa.value", E, "H-Anim 2.0 HAnimHumanoid.loa", "loa outside -1..4"},
      {"loa.incomplete", W, "H-Anim 2.0 §4.9.6 (LOA sets)",
       "standard joints of the declared (or --loa) LOA are missing"},
      {"loa.exceeds", W, "Schematron (requires minimum loa)",
       "a joint that belongs to a higher LOA than the declared one"},
      {"loa.undeclared", N, "H-Anim 2.0 HAnimHumanoid.loa", "no loa declared; the complete LOA found is reported"},
      // Default pose
      {"pose.rotation", E, "R3.3", "a joint rotated in the default pose (OGRE bind rotation not identity)"},
      {"pose.translation", E, "R3.3 / Schematron",
       "a translation on a joint other than humanoid_root in the default pose"},
      {"pose.scale", E, "R3.3", "a joint scale other than 1 1 1 in the default pose"},
      {"pose.center", E, "R3.3 / Schematron", "a joint other than humanoid_root without a center"},
      {"pose.side", E, "R3.1 / Schematron", "a left joint at -X or a right joint at +X"},
      {"pose.ground", E, "R3.2 / Schematron", "a joint center or site below the ground (Y < 0)"},
      {"pose.feet", W, "R3.2", "the lowest joint of a foot is not near Y = 0"},
      {"pose.origin", W, "R3.2", "the origin is not between the feet (or the root is off X = 0)"},
      {"pose.height", W, "R3.1 (metres)", "the figure is not 0.5-2.5 m tall (e.g. authored in centimetres)"},
      {"pose.symmetry", W, "R3.2 / Schematron", "an l_/r_ pair of centers that is not mirrored in X"},
      {"pose.humanoid-rotation", W, "Schematron (HAnimHumanoid)", "the humanoid itself is rotated"},
      // Skin
      {"skin.count-mismatch", E, "H-Anim 2.0 skinCoordIndex/skinCoordWeight, hanim.md §5",
       "a joint with different numbers of skin indices and weights"},
      {"skin.index-range", E, "H-Anim 2.0 skinCoordIndex", "a skin index outside skinCoord"},
      {"skin.no-coord", E, "H-Anim 2.0 skinCoord", "skin indices but no skinCoord"},
      {"skin.weight-range", W, "H-Anim 2.0 skinCoordWeight (0..1)", "a skin weight outside [0, 1]"},
      {"skin.weight-sum", W, "hanim.md §5 (weights are not normalised)",
       "vertices whose weights do not sum to about 1"},
      {"skin.unreferenced", W, "hanim.md §5", "skin vertices no joint moves"},
      {"joints.empty", W, "hanim.md §5 (X_ITE needs it)", "a skinned humanoid without a joints list"},
      {"joints.missing", W, "Schematron (HAnimJoint)", "a joint of the skeleton missing from the joints list"},
      {"joints.duplicate", W, "project", "a joint listed twice in the joints list"},
      {"joints.unknown", E, "project", "a joints list entry that is not a joint of this humanoid's skeleton"},
      // Version and components
      {"version.value", E, "Schematron (HAnimHumanoid)", "version other than 2.0 or 1.0 (1.1 for H-Anim 1.1 protos)"},
      {"version.x3d", W, "Schematron (HAnimHumanoid)", "an H-Anim 2.0 humanoid in an X3D 3.x file"},
      {"version.loa", W, "Schematron (HAnimHumanoid)", "loa given on a humanoid whose version is not 2.0"},
      {"component.missing", E, "Schematron hanimProfile", "HAnim nodes without profile Full or the HAnim component"},
      {"component.name", W, "Schematron hanimProfile", "component 'H-Anim' in X3D 4 or 'HAnim' in X3D 3"},
      {"version.motion", E, "Schematron (HAnimMotion)", "HAnimMotion in a file older than X3D 4.0"},
      // Animation
      {"anim.translation", W, "R3.7", "an animation that translates a joint other than humanoid_root"},
      // Fixing
      {"fix.applied", N, "project", "what --fix changed"},
      {"fix.skipped", N, "project", "a fixable finding --fix left alone, and why"},
  };
  return table;
}

const Rule& rule(std::string_view id) {
  for (const Rule& r : rules())
    if (id == r.id) return r;
  throw std::logic_error("hanim-validate: rule '" + std::string(id) + "' is not in the catalogue");
}

}  // namespace hanim::validate
