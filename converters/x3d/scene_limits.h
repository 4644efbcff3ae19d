// Count-before-expand for X3D scenes (docs/reliability.md): DEF/USE makes a scene a DAG whose tree expansion
// can be exponential (`<Group DEF="g1"><Group USE="g0"/><Group USE="g0"/></Group>`, 40 levels =
// 2^40 boxes). Every consumer walks the expanded tree, so the loader measures it first, in time
// linear in the DAG, and refuses a scene over the limits with a clear error instead of hanging.
#pragma once

#include <cstdint>

namespace hanim::x3d {

class Scene;

struct ExpansionLimits {
  /// Nodes of the scene after every USE is expanded (>= 1). Default 2,000,000 (the largest corpus
  /// file, JinLOA4, has about 8,000).
  uint64_t maxNodes = 2'000'000;
  /// Joints (HAnimJoint, H-Anim 1.x Joint prototype instances) after expansion. Default 65,535:
  /// OGRE's bone handles are 16-bit.
  uint64_t maxJoints = 65'535;
  /// Vertices after expansion: Coordinate/CoordinateDouble points (3 numbers each), plus an upper
  /// bound for each primitive (Box 24, Sphere 400, Cylinder 120, Cone 90). Default 20,000,000
  /// (the 20k-vertex sample Mira a thousand times; about 1 GB of OGRE XML once converted).
  uint64_t maxVertices = 20'000'000;
};

/// Throws InputError (rule "limit") at the outermost USE whose expansion crosses a limit (or at the
/// Scene when no single USE does). Linear in the number of nodes as written; no recursion.
void checkExpansion(const Scene& scene, const ExpansionLimits& limits);

}  // namespace hanim::x3d
