#include "viewer/cpu_skinning.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hanim::viewer {

void skinningPalette(const std::vector<Transform>& bindModel, const std::vector<Transform>& poseModel,
                     std::vector<glm::mat4>& palette) {
  palette.resize(std::min(bindModel.size(), poseModel.size()));
  skinningPalette(bindModel, poseModel, palette.data());
}

void skinningPalette(const std::vector<Transform>& bindModel, const std::vector<Transform>& poseModel,
                     glm::mat4* palette) {
  const size_t n = std::min(bindModel.size(), poseModel.size());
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
  // per-bone bind boxes of the vertices each bone moves (bone index -1: vertices that stay put)
  std::vector<int> boxOf(boneCount + 1, -1);
  auto grow = [&](int bone, const glm::vec3& p) {
    int& k = boxOf[bone < 0 ? boneCount : size_t(bone)];
    if (k < 0) {
      k = int(boneBoxes_.size());
      boneBoxes_.push_back({bone, p, p});
    }
    boneBoxes_[size_t(k)].lo = glm::min(boneBoxes_[size_t(k)].lo, p);
    boneBoxes_[size_t(k)].hi = glm::max(boneBoxes_[size_t(k)].hi, p);
  };
  for (size_t v = 0; v < n; ++v) {
    if (first_[v] == first_[v + 1]) {
      grow(followBone_, bindPositions_[v]);
      continue;
    }
    for (uint32_t k = first_[v]; k < first_[v + 1]; ++k) grow(influences_[k].bone, bindPositions_[v]);
  }
}

size_t SkinningRig::maxInfluences() const {
  size_t m = 0;
  for (size_t v = 0; v + 1 < first_.size(); ++v) m = std::max(m, size_t(first_[v + 1] - first_[v]));
  if (m == 0 && followBone_ >= 0 && vertexCount() > 0) m = 1;
  return m;
}

bool SkinningRig::packInfluences(size_t slots, uint16_t identityBone, float* bones, float* weights) const {
  const size_t n = vertexCount();
  for (size_t v = 0; v < n; ++v)
    if (first_[v + 1] - first_[v] > slots) return false;
  for (size_t v = 0; v < n; ++v) {
    float* b = bones + v * slots;
    float* w = weights + v * slots;
    for (size_t k = 0; k < slots; ++k) b[k] = float(identityBone), w[k] = 0.0f;
    const uint32_t f = first_[v], e = first_[v + 1];
    if (f == e) {
      // skin(): the follow bone, or the identity, with its full weight
      b[0] = followBone_ >= 0 ? float(followBone_) : float(identityBone);
      w[0] = 1.0f;
      continue;
    }
    for (uint32_t k = f; k < e; ++k) {
      b[k - f] = float(influences_[k].bone);
      w[k - f] = influences_[k].weight;
    }
  }
  return true;
}

void SkinningRig::skinnedBounds(const std::vector<glm::mat4>& palette, glm::vec3& lo, glm::vec3& hi) const {
  lo = glm::vec3(std::numeric_limits<float>::max());
  hi = glm::vec3(-std::numeric_limits<float>::max());
  const glm::mat4 identity(1.0f);
  for (const BoneBox& b : boneBoxes_) {
    const glm::mat4& m = b.bone >= 0 && size_t(b.bone) < palette.size() ? palette[size_t(b.bone)] : identity;
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 c((k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z);
      const glm::vec3 q(m * glm::vec4(c, 1.0f));
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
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
