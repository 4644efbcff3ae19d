// Coverage of a conversion: every H-Anim and animation node of the input — HAnimHumanoid,
// HAnimJoint, HAnimSegment, HAnimSite, HAnimDisplacer, HAnimMotion, TimeSensor and every
// interpolator (1.1 prototype instances and Inline'd files included) — with where it went: the
// skeleton, a bone, a submesh, a clip or a track, or the diagnostic that names it. A node that is
// in no humanoid gets a warning "hanim.outside"; one that nothing accounts for gets a warning
// "x3d.unaccounted" (a converter defect: the tests require that none ever does).
#pragma once

#include "converters/x3d/animation.h"
#include "converters/x3d/humanoid.h"
#include "converters/x3d2ogre/humanoid_mesh.h"
#include "converters/x3d2ogre/skeleton_output.h"
#include "core/diagnostics.h"

#include <string>
#include <vector>

namespace hanim::x3d {

struct CoverageEntry {
  std::string type;  ///< the node type as read ("HAnimJoint", "Joint" for a 1.1 prototype, ...)
  std::string node;  ///< DEF, else name, else ""
  Place place;
  /// "skeleton", "bone", "submesh", "clip", "track" (in the output); "diagnostic" (named by the
  /// diagnostic whose rule is `name`); "empty" (a segment without geometry: nothing to convert);
  /// "skipped" (not asked for: segments, sites and displacers under --clips-only).
  std::string in;
  /// The skeleton, bone or clip name; the submesh's material; a track's clip; a diagnostic's rule;
  /// the option that skipped it.
  std::string name;
};

/// What the conversion made of the input.
struct CoverageInput {
  const Scene* scene = nullptr;
  const std::vector<Humanoid>* humanoids = nullptr;
  const std::vector<std::vector<X3dClip>>* clips = nullptr;  ///< per humanoid
  size_t chosen = 0;                                         ///< the humanoid converted
  const SkeletonMapping* skeleton = nullptr;                 ///< its bones and animations
  const MeshBuild* mesh = nullptr;                           ///< nullptr under --clips-only
  std::vector<std::string> submeshMaterials;                 ///< per MeshBuild submesh: its material name
  std::string skeletonName;                                  ///< the output's base name
};

/// The entries in document order. Adds "hanim.outside" and "x3d.unaccounted" warnings to `diags`,
/// whose other diagnostics (those of the whole conversion) are what "named in a diagnostic" means.
std::vector<CoverageEntry> accountFor(const CoverageInput& in, Diagnostics& diags);

}  // namespace hanim::x3d
