// A procedural capsule humanoid with a walk clip: the viewer's built-in figure for --bench (three
// ~20k-vertex humanoids) and a model the tests can write to disk and load like a converted one.
// It follows pha-spec R3.1-R3.3: faces +Z, +Y up, +X is its left, soles at Y=0, every bind
// rotation identity, standard H-Anim joint names (an LOA1 subset of 16 joints).
#pragma once

#include "core/clip.h"
#include "core/mesh.h"
#include "core/skeleton.h"

#include <string>
#include <vector>

namespace hanim::viewer {

/// Tessellation of every capsule. Vertices per capsule = sides * (2 * capRings + bodyRings) + 2;
/// there are 19 capsules. Defaults give 19 * (24 * 42 + 2) = 19,190 vertices ("~20k").
struct MannequinDetail {
  int sides = 24;      ///< vertices around a capsule, >= 3
  int capRings = 8;    ///< rings per hemispherical end cap (poles excluded), >= 1
  int bodyRings = 26;  ///< rings along the cylinder, >= 2 (more bend more smoothly at joints)
  static MannequinDetail small() { return {12, 3, 4}; }  ///< 19 * (12 * 10 + 2) = 2,318 vertices, for tests
};

struct Mannequin {
  Skeleton skeleton;
  Mesh mesh;                   ///< two submeshes: "mannequin/suit" (body) and "mannequin/skin" (head, hands)
  std::vector<Clip> clips;     ///< "walk": one 1 s cycle (hips, knees, ankles, shoulders, elbows, root bob)
  std::string materialScript;  ///< an OGRE .material script defining the two materials
};

/// `suit` and `skin` are the diffuse RGB colours written to the material script.
Mannequin makeMannequin(const MannequinDetail& detail = {}, glm::vec3 suit = {0.25f, 0.35f, 0.75f},
                        glm::vec3 skin = {0.85f, 0.65f, 0.5f});

}  // namespace hanim::viewer
