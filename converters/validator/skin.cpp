// Skin: the browsers blend rest positions with unnormalised weights (hanim.md §5), so a missing
// weight, an index past skinCoord or a vertex whose weights do not sum to 1 shows as a vertex left
// behind or flying off. One diagnostic per joint for per-joint problems, one summary per humanoid
// for per-vertex ones (a broken skin would otherwise give thousands of lines, cf. Castle #57).
#include "converters/validator/skin.h"

#include <cmath>
#include <cstdio>

namespace hanim::validate {

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
std::string firstFew(const std::vector<size_t>& v) {
  std::string r;
  for (size_t i = 0; i < v.size() && i < 8; ++i) r += (i ? ", " : "") + std::to_string(v[i]);
  if (v.size() > 8) r += ", ...";
  return r;
}
}  // namespace

void checkSkin(const Figure& f, const SkinInput& skin) {
  std::vector<double> sum(skin.coordCount, 0.0);
  std::vector<int> refs(skin.coordCount, 0);
  bool anyIndex = false;
  for (const SkinJoint& s : skin.joints) {
    const FigureJoint& j = f.joints[s.joint];
    const std::string node = Figure::nodeOf(j);
    if (!s.indices.empty()) anyIndex = true;
    if (s.indices.size() != s.weights.size())
      f.emit("skin.count-mismatch", j.where,
             "joint '" + j.name + "' has " + std::to_string(s.indices.size()) + " skinCoordIndex values but " +
                 std::to_string(s.weights.size()) +
                 " skinCoordWeight values; write one weight per index (browsers disagree on the missing ones)",
             node);
    size_t outOfRange = 0;
    int32_t firstBad = 0;
    size_t badWeights = 0;
    double firstBadWeight = 0;
    for (size_t k = 0; k < s.indices.size(); ++k) {
      const int32_t idx = s.indices[k];
      if (skin.hasCoord && (idx < 0 || static_cast<size_t>(idx) >= skin.coordCount)) {
        if (!outOfRange++) firstBad = idx;
        continue;
      }
      if (!skin.hasCoord || k >= s.weights.size()) continue;
      sum[idx] += s.weights[k];
      ++refs[idx];
    }
    for (double w : s.weights)
      if (w < -1e-6 || w > 1 + 1e-6)
        if (!badWeights++) firstBadWeight = w;
    if (outOfRange)
      f.emit("skin.index-range", j.where,
             "joint '" + j.name + "' has " + std::to_string(outOfRange) + " skinCoordIndex value(s) outside 0.." +
                 std::to_string(static_cast<long long>(skin.coordCount) - 1) + " (first: " + std::to_string(firstBad) +
                 "); skinCoord has " + std::to_string(skin.coordCount) + " points",
             node);
    if (badWeights)
      f.emit("skin.weight-range", j.where,
             "joint '" + j.name + "' has " + std::to_string(badWeights) +
                 " skinCoordWeight value(s) outside [0, 1] (first: " + num(firstBadWeight) + ")",
             node);
  }
  if (anyIndex && !skin.hasCoord) {
    f.emit("skin.no-coord", f.where,
           "joints carry skinCoordIndex but the humanoid has no skinCoord Coordinate to index", {});
    return;
  }
  if (!skin.hasCoord || !anyIndex) return;
  std::vector<size_t> unreferenced, badSum;
  for (size_t v = 0; v < skin.coordCount; ++v) {
    if (!refs[v])
      unreferenced.push_back(v);
    else if (std::abs(sum[v] - 1.0) > 0.01)
      badSum.push_back(v);
  }
  if (!unreferenced.empty())
    f.emit("skin.unreferenced", skin.coordWhere,
           std::to_string(unreferenced.size()) + " of " + std::to_string(skin.coordCount) +
               " skin vertices are moved by no joint (vertex " + firstFew(unreferenced) +
               "); they stay at rest while the body moves",
           skin.coordNode);
  if (!badSum.empty())
    f.emit("skin.weight-sum", skin.coordWhere,
           std::to_string(badSum.size()) + " skin vertices have weights that do not sum to 1 (vertex " +
               firstFew(badSum) + ", sum " + num(sum[badSum[0]]) +
               "); the rest of the weight stays at the rest position",
           skin.coordNode);
}

}  // namespace hanim::validate
