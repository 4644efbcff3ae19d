#include "converters/x3d/time_warp.h"

#include <algorithm>

namespace hanim::x3d {

double ScalarCurve::at(double u, bool late) const {
  return interpolate(keys, values, u, late, [](double a, double b, double t) { return a + (b - a) * t; });
}

namespace {

/// The polyline with a point inserted wherever a segment's u crosses one of `keys` strictly
/// inside it: the crossing of a step key gives two points, the early then the late side in the
/// direction of travel.
std::vector<WarpPoint> crossings(const std::vector<WarpPoint>& line, const std::vector<double>& keys) {
  std::vector<WarpPoint> out;
  out.reserve(line.size() + keys.size() * 2);
  for (size_t i = 0; i < line.size(); ++i) {
    if (i > 0 && line[i].x > line[i - 1].x && line[i].u != line[i - 1].u) {
      const WarpPoint& a = line[i - 1];
      const WarpPoint& b = line[i];
      const bool up = b.u > a.u;
      const double lo = std::min(a.u, b.u), hi = std::max(a.u, b.u);
      auto first = std::upper_bound(keys.begin(), keys.end(), lo);
      auto last = std::lower_bound(keys.begin(), keys.end(), hi);
      std::vector<double> inside(first, last);  // lo < k < hi, with repeats for steps
      if (!up) std::reverse(inside.begin(), inside.end());
      for (size_t k = 0; k < inside.size();) {
        size_t n = k;
        while (n < inside.size() && inside[n] == inside[k]) ++n;
        const double key = inside[k];
        const double x = a.x + (key - a.u) / (b.u - a.u) * (b.x - a.x);
        if (n - k > 1) {
          out.push_back({x, key, !up});  // before the step in the direction of travel
          out.push_back({x, key, up});
        } else {
          out.push_back({x, key, true});
        }
        k = n;
      }
    }
    out.push_back(line[i]);
  }
  return out;
}

void dropDuplicates(std::vector<WarpPoint>& p) {
  p.erase(
      std::unique(p.begin(), p.end(),
                  [](const WarpPoint& a, const WarpPoint& b) { return a.x == b.x && a.u == b.u && a.late == b.late; }),
      p.end());
}

}  // namespace

std::vector<WarpPoint> warpPoints(const std::vector<ScalarCurve>& warps, const std::vector<double>& lastKeys) {
  std::vector<WarpPoint> line{{0.0, 0.0, true}, {1.0, 1.0, true}};
  for (const ScalarCurve& s : warps) {
    // the curve's own knots become points, then each point's u goes through the curve
    std::vector<WarpPoint> crossed = crossings(line, s.keys);
    std::vector<WarpPoint> next;
    next.reserve(crossed.size());
    for (size_t i = 0; i < crossed.size(); ++i) {
      const WarpPoint& p = crossed[i];
      const bool twin = (i + 1 < crossed.size() && crossed[i + 1].x == p.x && crossed[i + 1].u == p.u) ||
                        (i > 0 && crossed[i - 1].x == p.x && crossed[i - 1].u == p.u);
      if (twin || std::count(s.keys.begin(), s.keys.end(), p.u) < 2) {
        next.push_back({p.x, s.at(p.u, p.late), true});  // a crossing pair keeps its sides
        continue;
      }
      // A point exactly on a step key of s: the value just before it (arriving from below: the
      // early value, from above: the late one) and just after it (going up: late, down: early).
      const int before = i > 0 ? (crossed[i - 1].u < p.u ? -1 : crossed[i - 1].u > p.u ? 1 : 0) : 0;
      const int after = i + 1 < crossed.size() ? (crossed[i + 1].u > p.u ? 1 : crossed[i + 1].u < p.u ? -1 : 0) : 0;
      const bool lateBefore = before >= 0, lateAfter = after >= 0;
      if (i > 0) next.push_back({p.x, s.at(p.u, lateBefore), true});
      if (i + 1 < crossed.size() && (i == 0 || lateAfter != lateBefore))
        next.push_back({p.x, s.at(p.u, lateAfter), true});
      if (i == 0 && i + 1 >= crossed.size()) next.push_back({p.x, s.at(p.u, true), true});
    }
    dropDuplicates(next);
    line = std::move(next);
  }
  std::vector<WarpPoint> out = crossings(line, lastKeys);
  dropDuplicates(out);
  return out;
}

}  // namespace hanim::x3d
