#include "viewer/cpu_skinning.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hanim::viewer {

void skinningPalette(const std::vector<Transform>& bindModel, const std::vector<Transform>& poseModel,
                     std::vector<glm::mat4>& palette) {
  const size_t n = std::min(bindModel.size(), poseModel.size());
  palette.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::quat r = poseModel[i].rotation * glm::inverse(bindModel[i].rotation);
    const glm::vec3 s = poseModel[i].scale / bindModel[i].scale;
    glm::mat4 m = glm::mat4_cast(r);
    m[0] *= s.x;  // R * diag(S): scale the columns
    m[1] *= s.y;
    m[2] *= s.z;
    // translation: P - R S B
    const glm::vec3 t = poseModel[i].translation - glm::vec3(m * glm::vec4(bindModel[i].translation, 0.0f));
    m[3] = glm::vec4(t, 1.0f);
    palette[i] = m;
  }
}

SkinningRig::SkinningRig(const Geometry& g, const std::vector<BoneAssignment>& assignments, size_t boneCount)
    : bindPositions_(g.positions) {
  const size_t n = g.vertexCount();
  if (g.normals.size() == n) bindNormals_ = g.normals;
  std::vector<double> sum(n, 0.0);
  std::vector<uint32_t> count(n, 0);
  uint16_t lowest = std::numeric_limits<uint16_t>::max();
  for (const BoneAssignment& a : assignments) {
    lowest = std::min(lowest, a.bone);
    if (a.vertex < n && a.bone < boneCount) {
      sum[a.vertex] += a.weight;
      ++count[a.vertex];
    }
  }
  if (!assignments.empty() && lowest < boneCount) followBone_ = lowest;
  first_.assign(n + 1, 0);
  for (size_t v = 0; v < n; ++v) first_[v + 1] = first_[v] + (sum[v] > 0.0 ? count[v] : 0);
  influences_.resize(first_[n]);
  std::vector<uint32_t> fill(first_.begin(), first_.end() - 1);
  for (const BoneAssignment& a : assignments) {
    if (a.vertex >= n || a.bone >= boneCount || !(sum[a.vertex] > 0.0)) continue;
    const double s = sum[a.vertex];
    // the same rounding as core::skin: divide only when the sum is off by more than epsilon
    const float w = std::fabs(s - 1.0) > std::numeric_limits<float>::epsilon() ? float(double(a.weight) / s) : a.weight;
    influences_[fill[a.vertex]++] = {a.bone, w};
  }
}

void SkinningRig::skin(const std::vector<glm::mat4>& palette, float* positions, float* normals) const {
  const size_t n = vertexCount();
  const bool doNormals = normals != nullptr && hasNormals();
  const glm::mat4 identity(1.0f);
  auto matrixOf = [&](size_t bone) -> const glm::mat4& { return bone < palette.size() ? palette[bone] : identity; };
  for (size_t v = 0; v < n; ++v) {
    glm::mat4 m;
    const uint32_t b = first_[v], e = first_[v + 1];
    if (b == e) {
      if (followBone_ >= 0) {
        m = matrixOf(size_t(followBone_));
      } else {
        m = identity;
      }
    } else {
      m = influences_[b].weight * matrixOf(influences_[b].bone);
      for (uint32_t k = b + 1; k < e; ++k) m += influences_[k].weight * matrixOf(influences_[k].bone);
    }
    const glm::vec3& p = bindPositions_[v];
    const glm::vec4 q = m * glm::vec4(p, 1.0f);
    positions[3 * v + 0] = q.x;
    positions[3 * v + 1] = q.y;
    positions[3 * v + 2] = q.z;
    if (doNormals) {
      glm::vec3 nn = glm::mat3(m) * bindNormals_[v];
      const float l = glm::length(nn);
      if (l > 0.0f) nn /= l;
      normals[3 * v + 0] = nn.x;
      normals[3 * v + 1] = nn.y;
      normals[3 * v + 2] = nn.z;
    }
  }
}

}  // namespace hanim::viewer
