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

 private:
  struct Influence {
    uint16_t bone;
    float weight;  // already normalised
  };
  std::vector<glm::vec3> bindPositions_, bindNormals_;
  std::vector<uint32_t> first_;  // CSR: influences of vertex v are [first_[v], first_[v+1])
  std::vector<Influence> influences_;
  int followBone_ = -1;  // bone for unweighted vertices; -1 = they stay put
};

}  // namespace hanim::viewer
