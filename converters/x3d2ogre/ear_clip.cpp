// Ear clipping of one simple polygon in 3-D (Meisters' two-ears theorem; the classic O(n^2)
// algorithm as in Eberly, "Triangulation by Ear Clipping", 2002, with the speed-ups of mapbox
// earcut: only reflex vertices can lie inside an ear, and they are looked up in a uniform grid).
//
// The polygon is projected onto the plane of its Newell normal, so it works for the slightly
// non-planar faces real exporters write. Convex polygons have no reflex vertex and cost O(n).
// A work budget keeps pathological input (a huge, very concave or self-intersecting polygon)
// from going cubic: when it runs out, the remaining ring is fanned and the caller is told.
#include "converters/x3d2ogre/geometry.h"

#include <algorithm>
#include <cmath>

namespace hanim::x3d {
namespace {

// Grid cells and containment tests allowed per polygon before falling back to a fan (about
// 0.05 s of work on the project machine).
constexpr size_t kWorkBudget = 10'000'000;

struct Vec2 {
  double x, y;
};

double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  // twice the signed area of (a, b, c); > 0 when counter-clockwise
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Uniform grid of the reflex vertices, so an ear test looks only at the cells its triangle's
// bounding box covers. Entries are never removed: dead or no-longer-reflex vertices are skipped
// by the caller's flags (a vertex never turns reflex again once convex in a simple polygon).
class ReflexGrid {
 public:
  ReflexGrid(const std::vector<Vec2>& p, const std::vector<uint32_t>& reflex) {
    lo_ = hi_ = p[0];
    for (const Vec2& q : p) {
      lo_.x = std::min(lo_.x, q.x), lo_.y = std::min(lo_.y, q.y);
      hi_.x = std::max(hi_.x, q.x), hi_.y = std::max(hi_.y, q.y);
    }
    // about one reflex vertex per cell, cells roughly square (a comb is 1000 times wider than tall)
    const double w = hi_.x - lo_.x, h = hi_.y - lo_.y, r = std::max<double>(1, reflex.size());
    const double aspect = (w > 0 && h > 0) ? w / h : (w > 0 ? r : 1.0 / r);
    nx_ = static_cast<int>(std::clamp(std::round(std::sqrt(r * aspect)), 1.0, std::min(r, 4096.0)));
    ny_ = static_cast<int>(std::clamp(std::round(r / nx_), 1.0, 4096.0));
    sx_ = (hi_.x - lo_.x) > 0 ? nx_ / (hi_.x - lo_.x) : 0.0;
    sy_ = (hi_.y - lo_.y) > 0 ? ny_ / (hi_.y - lo_.y) : 0.0;
    start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
    for (uint32_t r : reflex) ++start_[cellOf(p[r]) + 1];
    for (size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
    items_.resize(reflex.size());
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    for (uint32_t r : reflex) items_[fill[cellOf(p[r])]++] = r;
  }

  /// Calls f(vertex) for every stored vertex in cells overlapping [a, b]; stops when f is true.
  /// Adds the cells visited to `work`.
  template <class F>
  bool any(Vec2 a, Vec2 b, size_t& work, F&& f) const {
    const int x0 = cx(a.x), x1 = cx(b.x), y0 = cy(a.y), y1 = cy(b.y);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        ++work;
        const size_t c = static_cast<size_t>(y) * nx_ + x;
        for (uint32_t k = start_[c]; k < start_[c + 1]; ++k)
          if (f(items_[k])) return true;
      }
    return false;
  }

 private:
  int cx(double x) const { return std::clamp(static_cast<int>((x - lo_.x) * sx_), 0, nx_ - 1); }
  int cy(double y) const { return std::clamp(static_cast<int>((y - lo_.y) * sy_), 0, ny_ - 1); }
  size_t cellOf(const Vec2& q) const { return static_cast<size_t>(cy(q.y)) * nx_ + cx(q.x); }

  Vec2 lo_{}, hi_{};
  int nx_ = 1, ny_ = 1;
  double sx_ = 0, sy_ = 0;
  std::vector<uint32_t> start_, items_;
};

}  // namespace

PolygonTriangulation triangulatePolygon(const std::vector<glm::dvec3>& polygon) {
  PolygonTriangulation out;
  const size_t n = polygon.size();
  if (n < 3) {
    out.degenerate = true;
    return out;
  }
  // Newell's normal: robust for concave and slightly non-planar polygons.
  glm::dvec3 normal(0.0);
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3& a = polygon[i];
    const glm::dvec3& b = polygon[(i + 1) % n];
    normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  out.normal = normal;
  double extent = 0.0;
  for (size_t i = 1; i < n; ++i) extent = std::max(extent, glm::length(polygon[i] - polygon[0]));
  const double len = glm::length(normal);
  if (!(len > 1e-12 * extent * extent) || !std::isfinite(len)) {
    out.degenerate = true;
    return out;
  }
  if (n == 3) {
    out.indices = {0, 1, 2};
    return out;
  }
  if (n == 4) {
    // Quads are most faces of real meshes: split along the shorter diagonal that leaves two
    // counter-clockwise triangles (one of the two always does for a simple quad).
    const glm::dvec3 &a = polygon[0], &b = polygon[1], &c = polygon[2], &d = polygon[3];
    auto ccw = [&](const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
      return glm::dot(glm::cross(q - p, r - p), normal) > 1e-12 * extent * extent * len;
    };
    const bool ac = ccw(a, b, c) && ccw(a, c, d), bd = ccw(b, c, d) && ccw(b, d, a);
    if (ac && (!bd || glm::length(c - a) <= glm::length(d - b))) {
      out.indices = {0, 1, 2, 0, 2, 3};
      return out;
    }
    if (bd) {
      out.indices = {1, 2, 3, 1, 3, 0};
      return out;
    }
    // a bow tie: the general path below does what can be done
  }

  // Orthonormal basis (u, v) of the plane with u x v = normal: the projection is CCW.
  const glm::dvec3 w = normal / len;
  const glm::dvec3 helper = std::abs(w.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, w));
  const glm::dvec3 v = glm::cross(w, u);
  std::vector<Vec2> p(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 d = polygon[i] - polygon[0];
    p[i] = {glm::dot(d, u), glm::dot(d, v)};
  }
  // Cross products below this are "collinear" (relative to the polygon's size).
  const double eps = 1e-12 * extent * extent;

  std::vector<uint32_t> prev(n), next(n);
  for (size_t i = 0; i < n; ++i) {
    prev[i] = static_cast<uint32_t>((i + n - 1) % n);
    next[i] = static_cast<uint32_t>((i + 1) % n);
  }
  std::vector<char> alive(n, 1), reflex(n, 0);
  std::vector<uint32_t> reflexList;
  auto convexAt = [&](uint32_t i) { return cross(p[prev[i]], p[i], p[next[i]]) > eps; };
  for (uint32_t i = 0; i < n; ++i)
    if (!convexAt(i)) reflex[i] = 1, reflexList.push_back(i);
  const ReflexGrid grid(p, reflexList);

  size_t work = 0;
  // b is an ear when it is strictly convex and no reflex (or collinear) vertex lies in or on
  // (a, b, c). Vertices at the same place as a, b or c are ignored: they are where the polygon
  // touches itself, not obstacles.
  auto isEar = [&](uint32_t b) {
    const uint32_t a = prev[b], c = next[b];
    const Vec2 &pa = p[a], &pb = p[b], &pc = p[c];
    if (!(cross(pa, pb, pc) > eps)) return false;
    const Vec2 lo{std::min({pa.x, pb.x, pc.x}), std::min({pa.y, pb.y, pc.y})};
    const Vec2 hi{std::max({pa.x, pb.x, pc.x}), std::max({pa.y, pb.y, pc.y})};
    auto same = [](const Vec2& s, const Vec2& t) { return s.x == t.x && s.y == t.y; };
    return !grid.any(lo, hi, work, [&](uint32_t r) {
      ++work;
      if (!alive[r] || !reflex[r] || r == a || r == b || r == c) return false;
      const Vec2& q = p[r];
      if (same(q, pa) || same(q, pb) || same(q, pc)) return false;
      return cross(pa, pb, q) >= -eps && cross(pb, pc, q) >= -eps && cross(pc, pa, q) >= -eps;
    });
  };
  auto clip = [&](uint32_t b) {
    const uint32_t a = prev[b], c = next[b];
    out.indices.insert(out.indices.end(), {a, b, c});
    alive[b] = 0;
    next[a] = c, prev[c] = a;
    // a neighbour can only become convex (simple polygons); refresh both flags
    reflex[a] = !convexAt(a);
    reflex[c] = !convexAt(c);
  };

  out.indices.reserve(3 * (n - 2));
  size_t remaining = n;
  uint32_t cur = 0;
  size_t misses = 0;  // consecutive non-ears since the last clip
  while (remaining > 3) {
    if (work > kWorkBudget) {
      out.fanFallback = true;
      break;
    }
    if (isEar(cur)) {
      const uint32_t after = next[cur];
      clip(cur);
      --remaining;
      // going back one vertex finds the ear the clip may have made there
      cur = prev[after];
      misses = 0;
      continue;
    }
    cur = next[cur];
    if (++misses < remaining) continue;
    // A whole lap without an ear: the polygon self-intersects or has collinear runs. Clip the
    // most convex vertex anyway (its triangle may overlap, but every input vertex stays covered).
    work += remaining;
    uint32_t best = cur;
    double bestCross = -INFINITY;
    uint32_t i = cur;
    for (size_t k = 0; k < remaining; ++k, i = next[i]) {
      const double c = cross(p[prev[i]], p[i], p[next[i]]);
      if (c > bestCross) bestCross = c, best = i;
    }
    const uint32_t after = next[best];
    clip(best);
    --remaining;
    cur = after;
    misses = 0;
  }
  if (remaining > 3 || out.fanFallback) {
    // fan the rest from the current vertex
    const uint32_t apex = cur;
    for (uint32_t b = next[apex]; next[b] != apex; b = next[b])
      out.indices.insert(out.indices.end(), {apex, b, next[b]});
  } else {
    out.indices.insert(out.indices.end(), {prev[cur], cur, next[cur]});
  }
  // Zero-area leftovers of collinear runs carry no surface: drop them.
  std::vector<uint32_t> kept;
  kept.reserve(out.indices.size());
  for (size_t t = 0; t + 2 < out.indices.size(); t += 3) {
    const uint32_t a = out.indices[t], b = out.indices[t + 1], c = out.indices[t + 2];
    if (std::abs(cross(p[a], p[b], p[c])) > eps) kept.insert(kept.end(), {a, b, c});
  }
  out.indices.swap(kept);
  return out;
}

std::vector<uint32_t> earClip(const std::vector<glm::dvec3>& polygon) { return triangulatePolygon(polygon).indices; }

}  // namespace hanim::x3d
