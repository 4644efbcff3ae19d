#include "core/mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hanim {

bool weightsLimited(const std::vector<BoneAssignment>& a, size_t maxPerVertex) {
  for (size_t i = 0; i < a.size();) {
    size_t j = i;
    double sum = 0.0;
    while (j < a.size() && a[j].vertex == a[i].vertex) {
      const BoneAssignment& x = a[j];
      if (!(x.weight > 0.0f)) return false;
      if (j > i && (a[j - 1].weight < x.weight || (a[j - 1].weight == x.weight && a[j - 1].bone >= x.bone)))
        return false;
      for (size_t k = i; k < j; ++k)
        if (a[k].bone == x.bone) return false;
      sum += x.weight;
      ++j;
    }
    if (j - i > maxPerVertex || std::fabs(sum - 1.0) > 1e-6) return false;
    if (j < a.size() && a[j].vertex < a[i].vertex) return false;
    i = j;
  }
  return true;
}

WeightReport limitWeights(std::vector<BoneAssignment>& a, size_t vertexCount, size_t maxPerVertex) {
  WeightReport rep;
  // merge duplicates and drop non-positive weights
  std::sort(a.begin(), a.end(), [](const BoneAssignment& x, const BoneAssignment& y) {
    return x.vertex != y.vertex ? x.vertex < y.vertex : x.bone < y.bone;
  });
  std::vector<BoneAssignment> merged;
  merged.reserve(a.size());
  for (const BoneAssignment& x : a) {
    if (!(x.weight > 0.0f)) continue;
    if (!merged.empty() && merged.back().vertex == x.vertex && merged.back().bone == x.bone)
      merged.back().weight += x.weight;
    else
      merged.push_back(x);
  }
  std::vector<BoneAssignment> out;
  out.reserve(merged.size());
  std::vector<bool> weighted(vertexCount, false);
  for (size_t i = 0; i < merged.size();) {
    size_t j = i;
    while (j < merged.size() && merged[j].vertex == merged[i].vertex) ++j;
    std::stable_sort(merged.begin() + long(i), merged.begin() + long(j),
                     [](const BoneAssignment& x, const BoneAssignment& y) { return x.weight > y.weight; });
    size_t keep = j - i;
    if (keep > maxPerVertex) {
      ++rep.verticesOverLimit;
      rep.influencesDropped += keep - maxPerVertex;
      for (size_t k = i + maxPerVertex; k < j; ++k)
        rep.maxDroppedWeight = std::max(rep.maxDroppedWeight, merged[k].weight);
      keep = maxPerVertex;
    }
    double sum = 0.0;
    for (size_t k = i; k < i + keep; ++k) sum += merged[k].weight;
    const bool renorm = std::fabs(sum - 1.0) > 1e-6;
    if (renorm) ++rep.verticesRenormalised;
    for (size_t k = i; k < i + keep; ++k) {
      BoneAssignment x = merged[k];
      if (renorm) x.weight = float(double(x.weight) / sum);
      out.push_back(x);
    }
    if (merged[i].vertex < vertexCount) weighted[merged[i].vertex] = true;
    i = j;
  }
  for (bool w : weighted)
    if (!w) ++rep.verticesUnweighted;
  a = std::move(out);
  return rep;
}

SkinnedVertices skin(const Geometry& g, const std::vector<BoneAssignment>& assignments,
                     const std::vector<Transform>& bindModel, const std::vector<Transform>& poseModel) {
  const size_t n = g.vertexCount();
  const size_t nb = std::min(bindModel.size(), poseModel.size());
  // per-bone offset: v -> P + R (S * (v - B))
  struct Offset {
    glm::vec3 p, b, s;
    glm::quat r;
  };
  std::vector<Offset> off(nb);
  for (size_t i = 0; i < nb; ++i) {
    off[i].p = poseModel[i].translation;
    off[i].b = bindModel[i].translation;
    off[i].s = poseModel[i].scale / bindModel[i].scale;
    off[i].r = poseModel[i].rotation * glm::inverse(bindModel[i].rotation);
  }
  std::vector<double> sum(n, 0.0);
  uint16_t lowest = std::numeric_limits<uint16_t>::max();
  for (const BoneAssignment& x : assignments) {
    if (x.vertex < n && x.bone < nb) sum[x.vertex] += x.weight;
    lowest = std::min(lowest, x.bone);
  }
  SkinnedVertices out;
  out.positions.assign(n, glm::vec3(0.0f));
  const bool hasNormals = g.normals.size() == n;
  if (hasNormals) out.normals.assign(n, glm::vec3(0.0f));
  for (const BoneAssignment& x : assignments) {
    if (x.vertex >= n || x.bone >= nb || !(sum[x.vertex] > 0.0)) continue;
    const float w = std::fabs(sum[x.vertex] - 1.0) > std::numeric_limits<float>::epsilon()
                        ? float(double(x.weight) / sum[x.vertex])
                        : x.weight;
    const Offset& o = off[x.bone];
    out.positions[x.vertex] += w * (o.p + o.r * (o.s * (g.positions[x.vertex] - o.b)));
    if (hasNormals) out.normals[x.vertex] += w * (o.r * (o.s * g.normals[x.vertex]));
  }
  for (size_t v = 0; v < n; ++v) {
    if (sum[v] > 0.0) continue;
    if (lowest < nb) {
      const Offset& o = off[lowest];
      out.positions[v] = o.p + o.r * (o.s * (g.positions[v] - o.b));
      if (hasNormals) out.normals[v] = o.r * (o.s * g.normals[v]);
    } else {
      out.positions[v] = g.positions[v];
      if (hasNormals) out.normals[v] = g.normals[v];
    }
  }
  if (hasNormals)
    for (glm::vec3& nrm : out.normals) {
      const float l = glm::length(nrm);
      if (l > 0.0f) nrm /= l;
    }
  return out;
}

}  // namespace hanim
