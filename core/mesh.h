// Triangle meshes with per-vertex bone weights, and linear-blend skinning.
#pragma once

#include "core/transform.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hanim {

class Skeleton;

/// A bone's influence on a vertex (OGRE <vertexboneassignment>).
struct BoneAssignment {
  uint32_t vertex = 0;  ///< index into the owning geometry
  uint16_t bone = 0;    ///< bone index (OGRE bone id)
  float weight = 0.0f;  ///< in (0, 1]; the weights of one vertex sum to 1 after limitWeights()
  bool operator==(const BoneAssignment& o) const { return vertex == o.vertex && bone == o.bone && weight == o.weight; }
};

/// Vertex attributes. Every non-empty array has one entry per position.
struct Geometry {
  std::vector<glm::vec3> positions;         ///< metres, model space, bind pose
  std::vector<glm::vec3> normals;           ///< unit length; empty = none
  std::vector<std::vector<glm::vec2>> uvs;  ///< 0..8 sets of (u, v); v points down (OGRE/D3D)
  std::vector<glm::vec4> colours;           ///< diffuse RGBA in [0, 1]; empty = none
  size_t vertexCount() const { return positions.size(); }
};

/// A part of the mesh drawn with one material.
struct SubMesh {
  std::string material;  ///< OGRE material name; unique per submesh in a written mesh
  bool useSharedVertices = false;
  Geometry geometry;                        ///< used when !useSharedVertices
  std::vector<uint32_t> indices;            ///< triangle list, 3 per triangle
  std::vector<BoneAssignment> assignments;  ///< for `geometry` (when !useSharedVertices)
};

struct Mesh {
  Geometry shared;                                ///< shared geometry (may be empty)
  std::vector<BoneAssignment> sharedAssignments;  ///< for `shared`
  std::vector<SubMesh> submeshes;
  std::string skeletonLink;  ///< OGRE <skeletonlink name>, e.g. "Jin.skeleton"; empty = none

  const Geometry& geometryOf(const SubMesh& s) const { return s.useSharedVertices ? shared : s.geometry; }
};

/// Report of limitWeights().
struct WeightReport {
  size_t verticesOverLimit = 0;  ///< vertices that had more than `maxPerVertex` influences
  size_t influencesDropped = 0;  ///< influences removed (lowest first)
  size_t verticesRenormalised = 0;
  size_t verticesUnweighted = 0;  ///< vertices with no influence at all (left as they are)
  float maxDroppedWeight = 0.0f;  ///< largest weight removed, before renormalisation
};

/// Keeps at most `maxPerVertex` influences per vertex (the lowest are dropped; ties keep the lower
/// bone index), drops non-positive weights, merges duplicate (vertex, bone) pairs, and renormalises
/// each vertex's weights to sum 1. Assignments come out sorted by (vertex, weight descending, bone).
WeightReport limitWeights(std::vector<BoneAssignment>& assignments, size_t vertexCount, size_t maxPerVertex = 4);

/// True when limitWeights(assignments, ..., maxPerVertex) would leave `assignments` as they are:
/// sorted as it sorts them, at most `maxPerVertex` positive weights per vertex, no bone twice on a
/// vertex, each vertex's weights summing to 1 within 1e-6.
bool weightsLimited(const std::vector<BoneAssignment>& assignments, size_t maxPerVertex = 4);

/// Skinned geometry: positions and normals of one Geometry after skinning.
struct SkinnedVertices {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
};

/// Linear-blend skinning exactly as OGRE 1.12 does it (ogre-xml.md §5.7):
/// v' = sum_i w_i (P_i + R_i (S_i * (v - B_i))), with P/R/S the bone's model-space position,
/// rotation and scale now, B_i its bind model-space position, R_i = Rnow * Rbind^-1,
/// S_i = Snow / Sbind. Weights of a vertex are divided by their sum when it is not 1; vertices
/// with no assignment follow the lowest bone index used by the geometry (OGRE's blend index 0),
/// or stay put when there is none. Normals use R_i * S_i and are renormalised.
SkinnedVertices skin(const Geometry& geometry, const std::vector<BoneAssignment>& assignments,
                     const std::vector<Transform>& bindModel, const std::vector<Transform>& poseModel);

}  // namespace hanim
