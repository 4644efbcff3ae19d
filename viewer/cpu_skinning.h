// Per-frame linear-blend skinning on the CPU, in place, for the viewer's frame loop.
//
// Same maths as core::skin (OGRE 1.12, ogre-xml.md §5.7) but prepared once and written straight
// into the float arrays VTK draws from, with no allocation per frame:
//   v' = sum_i w_i M_i v,  M_i = T(P_i) * R_i * S_i * T(-B_i),  R_i = Rnow * Rbind^-1,
//   S_i = Snow / Sbind;  n' = normalise(sum_i w_i (R_i S_i) n)   (OGRE skins normals with the
// same linear part, not with the inverse transpose).
#pragma once

#include "core/mesh.h"
#include "core/transform.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace hanim::viewer {

/// One skinning matrix per bone: model-space bind pose to model-space current pose.
/// `palette` is resized to min(bindModel.size(), poseModel.size()).
void skinningPalette(const std::vector<Transform>& bindModel, const std::vector<Transform>& poseModel,
                     std::vector<glm::mat4>& palette);
/// The same into `palette` (min(bindModel.size(), poseModel.size()) matrices written).
void skinningPalette(const std::vector<Transform>& bindModel, const std::vector<Transform>& poseModel,
                     glm::mat4* palette);

/// The influences of one Geometry, prepared for repeated skinning.
class SkinningRig {
 public:
  SkinningRig() = default;
  /// `boneCount` bounds the bone indices: assignments to a bone >= boneCount or to a vertex
  /// outside the geometry are ignored (as core::skin does). Weights of a vertex are divided by
  /// their sum when it differs from 1 by more than float epsilon. A vertex with no usable
  /// assignment follows the lowest bone index assigned anywhere in the geometry (OGRE's blend
  /// index 0), or keeps its bind position when the geometry has no assignment at all.
  SkinningRig(const Geometry& geometry, const std::vector<BoneAssignment>& assignments, size_t boneCount);

  size_t vertexCount() const { return bindPositions_.size(); }
  bool hasNormals() const { return !bindNormals_.empty(); }
  /// True when no vertex is influenced by a bone (a static mesh: skin() copies the bind pose).
  bool isStatic() const { return influences_.empty() && followBone_ < 0; }

  /// Writes vertexCount() xyz triples to `positions` and, when hasNormals() and `normals` is not
  /// null, unit normals to `normals`. `palette` comes from skinningPalette(); bones missing from
  /// it count as identity.
  void skin(const std::vector<glm::mat4>& palette, float* positions, float* normals) const;

  /// The largest number of influences of one vertex (0 for a static mesh; 1 when only the
  /// unweighted vertices follow a bone).
  size_t maxInfluences() const;
  /// The influences as fixed slots for the GPU (gpu_skinning.h): `slots` bone indices and weights
  /// per vertex into `bones` and `weights` (vertexCount() * slots floats each), in the order skin()
  /// sums them, so both paths add the same products in the same order. Unused slots and vertices
  /// that keep their bind position get bone `identityBone` (a palette entry holding the identity)
  /// with weight 0 (1 for the bind-position vertices). Returns false, writing nothing, when a vertex
  /// has more than `slots` influences.
  bool packInfluences(size_t slots, uint16_t identityBone, float* bones, float* weights) const;

  /// A conservative box of the skinned mesh: for every bone, the bind-pose box of the vertices it
  /// influences, moved by that bone's matrix (its 8 corners); the union over bones. A skinned
  /// vertex is a weighted mean (weights sum to 1) of points M_i v each inside bone i's moved box,
  /// so it lies inside the union's box. Empty geometry gives lo > hi.
  void skinnedBounds(const std::vector<glm::mat4>& palette, glm::vec3& lo, glm::vec3& hi) const;

 private:
  struct Influence {
    uint16_t bone;
    float weight;  // already normalised
  };
  std::vector<glm::vec3> bindPositions_, bindNormals_;
  std::vector<uint32_t> first_;  // CSR: influences of vertex v are [first_[v], first_[v+1])
  std::vector<Influence> influences_;
  int followBone_ = -1;  // bone for unweighted vertices; -1 = they stay put
  struct BoneBox {
    int bone;  // -1: the vertices that stay put (identity)
    glm::vec3 lo, hi;
  };
  std::vector<BoneBox> boneBoxes_;  // for skinnedBounds()
};

}  // namespace hanim::viewer
