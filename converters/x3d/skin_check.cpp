// Skin: the browsers blend rest positions with unnormalised weights (hanim.md §5), so a missing
// weight, an index past skinCoord or a vertex whose weights do not sum to 1 shows as a vertex left
// behind or flying off.
#include "converters/x3d/skin_check.h"

#include <cmath>
#include <cstdio>

namespace hanim::x3d {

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

SkinWeights checkSkin(const SkinInput& skin, SkinUse use, Diagnostics& d) {
  const bool convert = use == SkinUse::Convert;
  const auto at = [&](Severity validateSeverity, Severity convertSeverity, const Place& p, const std::string& message,
                      const char* rule) -> Diagnostic& {
    return d.add(convert ? convertSeverity : validateSeverity, p.file, p.line, p.column, message, rule);
  };
  // A skinCoord without points is an absent skin: indices into it are warned about once and ignored
  // (older exporters write an empty placeholder), not an index-range error per joint.
  const bool usable = skin.hasCoord && skin.coordCount > 0;
  SkinWeights weights(usable ? skin.coordCount : 0);
  std::vector<double> sum(weights.size(), 0.0);
  std::vector<int> refs(weights.size(), 0);
  size_t jointsWithIndices = 0;
  for (size_t ji = 0; ji < skin.joints.size(); ++ji) {
    const SkinJoint& s = skin.joints[ji];
    if (!s.indices.empty()) ++jointsWithIndices;
    if (s.indices.size() != s.weights.size())
      at(Severity::Error, Severity::Warning, s.place,
         "joint '" + s.name + "' has " + std::to_string(s.indices.size()) + " skinCoordIndex values but " +
             std::to_string(s.weights.size()) + " skinCoordWeight values; " +
             (!convert ? "write one weight per index (browsers disagree on the missing ones)"
              : s.indices.size() > s.weights.size() ? "indices without a weight get weight 1"
                                                    : "the extra weights are ignored"),
         "skin.count-mismatch")
          .node = s.node;
    size_t outOfRange = 0, badWeights = 0;
    int32_t firstBad = 0;
    double firstBadWeight = 0;
    for (size_t k = 0; k < s.indices.size() && usable; ++k) {
      const int32_t idx = s.indices[k];
      if (idx < 0 || size_t(idx) >= skin.coordCount) {
        if (!outOfRange++) firstBad = idx;
        continue;
      }
      if (k >= s.weights.size() && !convert) continue;
      const double w = k < s.weights.size() ? s.weights[k] : 1.0;
      if (convert && !(w > 0)) continue;  // the converter ignores them; the validator counts them
      sum[size_t(idx)] += w;
      ++refs[size_t(idx)];
      if (w > 0) weights[size_t(idx)].push_back({uint16_t(ji), float(w)});
    }
    for (double w : s.weights)
      if (w < -1e-6 || w > 1 + 1e-6)
        if (!badWeights++) firstBadWeight = w;
    if (outOfRange)
      at(Severity::Error, Severity::Error, s.place,
         "joint '" + s.name + "' has " + std::to_string(outOfRange) + " skinCoordIndex value(s) outside 0.." +
             std::to_string(static_cast<long long>(skin.coordCount) - 1) + " (first: " + std::to_string(firstBad) +
             "); skinCoord has " + std::to_string(skin.coordCount) + " points",
         "skin.index-range")
          .node = s.node;
    if (badWeights)
      at(Severity::Warning, Severity::Warning, s.place,
         "joint '" + s.name + "' has " + std::to_string(badWeights) +
             " skinCoordWeight value(s) outside [0, 1] (first: " + num(firstBadWeight) + ")" +
             (convert ? "; weights of 0 or less are ignored" : ""),
         "skin.weight-range")
          .node = s.node;
  }
  if (jointsWithIndices && !usable) {
    at(Severity::Error, Severity::Warning, skin.hasCoord ? skin.coordPlace : skin.humanoidPlace,
       std::to_string(jointsWithIndices) + " joint(s) carry skinCoordIndex but the humanoid has " +
           (skin.hasCoord ? "an empty skinCoord (no points)" : "no skinCoord Coordinate") + " to index" +
           (convert ? "; they are ignored" : ""),
       "skin.no-coord");
    return weights;
  }
  if (!usable || !jointsWithIndices) return weights;
  std::vector<size_t> unreferenced, badSum;
  for (size_t v = 0; v < skin.coordCount; ++v) {
    if (!refs[v])
      unreferenced.push_back(v);
    else if (std::abs(sum[v] - 1.0) > 0.01)
      badSum.push_back(v);
  }
  if (!unreferenced.empty())
    at(Severity::Warning, Severity::Warning, skin.coordPlace,
       std::to_string(unreferenced.size()) + " of " + std::to_string(skin.coordCount) +
           " skin vertices are moved by no joint (vertex " + firstFew(unreferenced) + "); " +
           (convert ? "they follow the root bone '" + skin.rootJoint + "'"
                    : std::string("they stay at rest while the body moves")),
       "skin.unreferenced")
        .node = skin.coordNode;
  if (!badSum.empty())
    at(Severity::Warning, Severity::Warning, skin.coordPlace,
       std::to_string(badSum.size()) + " skin vertices have weights that do not sum to 1 (vertex " + firstFew(badSum) +
           ", sum " + num(sum[badSum[0]]) + "); " +
           (convert ? "they are renormalised (OGRE blends normalised weights)"
                    : "the rest of the weight stays at the rest position"),
       "skin.weight-sum")
        .node = skin.coordNode;
  return weights;
}

}  // namespace hanim::x3d
