// The back end shared by the X3D polygon nodes: degenerate faces out, polygons ear-clipped,
// normals given or generated (angle weighted, creaseAngle), vertices split where attributes
// differ. Everything is linear in the number of corners except normal smoothing, which is
// quadratic in the valence of a coordinate (capped, see kMaxCreaseValence).
#include "converters/x3d2ogre/geometry_builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace hanim::x3d::detail {

void GeometryReporter::warn(const std::string& rule, const std::string& message) {
  if (++counts_[rule] <= kPerRule)
    diags_.warning(where_.file, where_.line, where_.column, node_ + ": " + message, rule);
}

void GeometryReporter::finish() {
  if (finished_) return;
  finished_ = true;
  for (const auto& [rule, n] : counts_)
    if (n > kPerRule)
      diags_.note(where_.file, where_.line, where_.column,
                  node_ + ": " + std::to_string(n - kPerRule) + " more warnings like the above not shown", rule);
}

namespace {

// Above this many faces around one coordinate, crease smoothing (pairwise) is skipped there and
// the faces keep their own normals: 2048^2 tests is the most one coordinate may cost.
constexpr size_t kMaxCreaseValence = 2048;

// Cross products (twice the area) below this fraction of the face's squared size are zero area.
constexpr double kDegenerate = 1e-12;

struct Hasher {
  static uint64_t mix(uint64_t h, uint64_t v) {
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h;
  }
  static uint64_t bits(double d) {
    d += 0.0;  // -0.0 and 0.0 are the same attribute value
    uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    return b;
  }
  static uint64_t finalise(uint64_t h) {  // splitmix64's finaliser: spreads the low bits
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    return h ^ (h >> 31);
  }
};

bool sameBits(const glm::dvec3& a, const glm::dvec3& b) {
  return Hasher::bits(a.x) == Hasher::bits(b.x) && Hasher::bits(a.y) == Hasher::bits(b.y) &&
         Hasher::bits(a.z) == Hasher::bits(b.z);
}
bool sameBits(const glm::dvec2& a, const glm::dvec2& b) {
  return Hasher::bits(a.x) == Hasher::bits(b.x) && Hasher::bits(a.y) == Hasher::bits(b.y);
}
bool sameBits(const glm::dvec4& a, const glm::dvec4& b) {
  return Hasher::bits(a.x) == Hasher::bits(b.x) && Hasher::bits(a.y) == Hasher::bits(b.y) &&
         Hasher::bits(a.z) == Hasher::bits(b.z) && Hasher::bits(a.w) == Hasher::bits(b.w);
}

// Interior angle of a polygon corner (0..2pi), about the face normal: the weight of the face in
// the corner's smoothed normal (Thürmer & Wüthrich, "Computing vertex normals from polygonal
// facets", 1998) — independent of how the face is tessellated and of mesh density.
double cornerAngle(const glm::dvec3& prev, const glm::dvec3& at, const glm::dvec3& next, const glm::dvec3& n) {
  const glm::dvec3 e1 = next - at, e2 = prev - at;
  const double s = glm::dot(glm::cross(e1, e2), n), c = glm::dot(e1, e2);
  if (s == 0.0 && c == 0.0) return 0.0;  // a zero-length edge
  double a = std::atan2(s, c);
  if (a < 0) a += 2 * M_PI;
  return a;
}

}  // namespace

TriangleMesh buildTriangleMesh(const FaceList& faces, const BuildInput& in, GeometryReporter& report) {
  const std::vector<glm::dvec3>& coords = *in.coords;
  TriangleMesh out;

  // 1. Faces kept, with repeated consecutive coordinates removed, in CCW order.
  std::vector<Corner> kc;              // kept corners
  std::vector<uint32_t> keptStart{0};  // kept face k: kc[keptStart[k], keptStart[k + 1])
  std::vector<glm::dvec3> faceNormal;  // per kept face, unit
  std::vector<uint32_t> tri;           // 3 per triangle, indices into kc
  kc.reserve(faces.corners.size());
  faceNormal.reserve(faces.faceCount());
  tri.reserve(faces.corners.size() * 3);
  std::vector<glm::dvec3> polygon;
  for (size_t f = 0; f < faces.faceCount(); ++f) {
    const size_t begin = kc.size();
    for (uint32_t k = faces.faceStart[f]; k < faces.faceStart[f + 1]; ++k) {
      const Corner& c = faces.corners[k];
      if (kc.size() > begin && kc.back().coord == c.coord) continue;
      kc.push_back(c);
    }
    while (kc.size() - begin > 1 && kc.back().coord == kc[begin].coord) kc.pop_back();  // closing repeat
    if (!in.ccw) std::reverse(kc.begin() + begin, kc.end());
    const size_t n = kc.size() - begin;
    auto where = [&] {
      return std::string(in.faceWord) + " " + std::to_string(f) + " (" + in.indexField + " position " +
             std::to_string(faces.faceSource[f]) + ")";
    };
    if (n < 3) {
      report.warn("x3d.geometry.degenerate", where() + " has fewer than 3 distinct coordinates; skipped");
      kc.resize(begin);
      continue;
    }
    glm::dvec3 newell;
    if (n == 3) {
      const glm::dvec3 &a = coords[kc[begin].coord], &b = coords[kc[begin + 1].coord], &c = coords[kc[begin + 2].coord];
      newell = glm::cross(b - a, c - a);
      const double size2 = std::max({glm::dot(b - a, b - a), glm::dot(c - a, c - a), glm::dot(c - b, c - b)});
      const double len = glm::length(newell);
      if (!(len > kDegenerate * size2) || !std::isfinite(len)) {
        report.warn("x3d.geometry.degenerate", where() + " has zero area; skipped");
        kc.resize(begin);
        continue;
      }
      const uint32_t b0 = static_cast<uint32_t>(begin);
      tri.insert(tri.end(), {b0, b0 + 1, b0 + 2});
    } else {
      polygon.clear();
      for (size_t k = begin; k < kc.size(); ++k) polygon.push_back(coords[kc[k].coord]);
      const PolygonTriangulation t = triangulatePolygon(polygon);
      if (t.degenerate || t.indices.empty()) {
        report.warn("x3d.geometry.degenerate", where() + " has zero area; skipped");
        kc.resize(begin);
        continue;
      }
      if (t.fanFallback)
        report.warn("x3d.geometry.triangulation", where() + " with " + std::to_string(n) +
                                                      " vertices is too complex to ear-clip in time; the rest of it "
                                                      "was triangulated as a fan, which may overlap");
      for (uint32_t i : t.indices) tri.push_back(static_cast<uint32_t>(begin) + i);
      newell = t.normal;
    }
    faceNormal.push_back(glm::normalize(newell));
    keptStart.push_back(static_cast<uint32_t>(kc.size()));
  }
  const size_t keptFaces = faceNormal.size();
  std::vector<uint32_t> cornerFace(kc.size());
  for (uint32_t f = 0; f < keptFaces; ++f)
    for (uint32_t k = keptStart[f]; k < keptStart[f + 1]; ++k) cornerFace[k] = f;

  // 2. A normal per corner.
  std::vector<glm::dvec3> cornerNormal(kc.size());
  if (in.normals) {
    size_t bad = 0;
    for (size_t k = 0; k < kc.size(); ++k) {
      if (kc[k].normal < 0) {  // a bad normalIndex, already warned
        cornerNormal[k] = faceNormal[cornerFace[k]];
        continue;
      }
      const glm::dvec3 n = (*in.normals)[kc[k].normal];
      const double len = glm::length(n);
      if (len > 0 && std::isfinite(len)) {
        cornerNormal[k] = n / len;
      } else {
        cornerNormal[k] = faceNormal[cornerFace[k]];
        ++bad;
      }
    }
    if (bad)
      report.warn("x3d.geometry.normal", std::to_string(bad) +
                                             " corners use a zero-length or non-finite normal; the face normal is "
                                             "used there instead");
  } else if (in.generation == NormalGeneration::Flat) {
    for (size_t k = 0; k < kc.size(); ++k) cornerNormal[k] = faceNormal[cornerFace[k]];
  } else {
    std::vector<double> weight(kc.size());
    for (uint32_t f = 0; f < keptFaces; ++f) {
      const uint32_t s = keptStart[f], e = keptStart[f + 1];
      for (uint32_t k = s; k < e; ++k) {
        const uint32_t p = k == s ? e - 1 : k - 1, q = k + 1 == e ? s : k + 1;
        weight[k] = cornerAngle(coords[kc[p].coord], coords[kc[k].coord], coords[kc[q].coord], faceNormal[f]);
      }
    }
    // corners around each coordinate (CSR)
    std::vector<uint32_t> start(coords.size() + 1, 0), around(kc.size());
    for (const Corner& c : kc) ++start[c.coord + 1];
    for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    {
      std::vector<uint32_t> fill(start.begin(), start.end() - 1);
      for (uint32_t k = 0; k < kc.size(); ++k) around[fill[kc[k].coord]++] = k;
    }
    const bool smoothAll = in.generation == NormalGeneration::Smooth || in.creaseAngle >= M_PI;
    // angle <= creaseAngle  <=>  cos >= cos(creaseAngle); the slack keeps exact cases (a cube's
    // right angles with creaseAngle = pi/2) on the smooth side despite rounding
    const double cosCrease = std::cos(std::max(0.0, in.creaseAngle)) - 1e-12;
    size_t capped = 0;
    for (size_t v = 0; v < coords.size(); ++v) {
      const uint32_t s = start[v], e = start[v + 1];
      if (s == e) continue;
      if (smoothAll) {
        glm::dvec3 sum(0.0);
        for (uint32_t i = s; i < e; ++i) sum += weight[around[i]] * faceNormal[cornerFace[around[i]]];
        const double len = glm::length(sum);
        for (uint32_t i = s; i < e; ++i)
          cornerNormal[around[i]] = len > 1e-12 ? sum / len : faceNormal[cornerFace[around[i]]];
        continue;
      }
      if (e - s > kMaxCreaseValence) {
        ++capped;
        for (uint32_t i = s; i < e; ++i) cornerNormal[around[i]] = faceNormal[cornerFace[around[i]]];
        continue;
      }
      // Summed in the same order for every corner, so corners whose faces smooth with the same
      // set of faces get bit-identical normals and merge into one vertex.
      for (uint32_t i = s; i < e; ++i) {
        const glm::dvec3& mine = faceNormal[cornerFace[around[i]]];
        glm::dvec3 sum(0.0);
        for (uint32_t j = s; j < e; ++j) {
          const glm::dvec3& other = faceNormal[cornerFace[around[j]]];
          if (glm::dot(mine, other) >= cosCrease) sum += weight[around[j]] * other;
        }
        const double len = glm::length(sum);
        cornerNormal[around[i]] = len > 1e-12 ? sum / len : mine;
      }
    }
    if (capped)
      report.warn("x3d.geometry.normal", std::to_string(capped) + " coordinates are shared by more than " +
                                             std::to_string(kMaxCreaseValence) +
                                             " faces; they were not smoothed (face normals used)");
  }

  // 3. Split vertices: one per distinct (coordinate, normal, uv, colour), in order of first use.
  const bool hasUv = in.uvs != nullptr, hasColour = in.colours != nullptr;
  size_t cap = 16;
  while (cap < kc.size() * 2) cap <<= 1;
  const uint32_t kEmpty = UINT32_MAX;
  std::vector<uint32_t> table(cap, kEmpty);
  std::vector<uint32_t> vertexOf(kc.size());
  out.positions.reserve(kc.size());
  out.normals.reserve(kc.size());
  out.sourceCoord.reserve(kc.size());
  for (size_t k = 0; k < kc.size(); ++k) {
    const Corner& c = kc[k];
    const glm::dvec3& n = cornerNormal[k];
    uint64_t h = Hasher::mix(static_cast<uint64_t>(c.coord), Hasher::bits(n.x));
    h = Hasher::mix(Hasher::mix(h, Hasher::bits(n.y)), Hasher::bits(n.z));
    glm::dvec2 uv(0.0);
    glm::dvec4 colour(1.0);  // the fallback for a bad colorIndex
    if (hasUv) {
      if (c.uv >= 0) uv = (*in.uvs)[c.uv];
      h = Hasher::mix(Hasher::mix(h, Hasher::bits(uv.x)), Hasher::bits(uv.y));
    }
    if (hasColour) {
      if (c.colour >= 0) colour = (*in.colours)[c.colour];
      h = Hasher::mix(Hasher::mix(h, Hasher::bits(colour.x)), Hasher::bits(colour.y));
      h = Hasher::mix(Hasher::mix(h, Hasher::bits(colour.z)), Hasher::bits(colour.w));
    }
    size_t slot = Hasher::finalise(h) & (cap - 1);
    for (;; slot = (slot + 1) & (cap - 1)) {
      const uint32_t v = table[slot];
      if (v == kEmpty) {
        const uint32_t nv = static_cast<uint32_t>(out.positions.size());
        table[slot] = nv;
        out.positions.push_back(coords[c.coord]);
        out.normals.push_back(n);
        out.sourceCoord.push_back(c.coord);
        if (hasUv) out.uvs.push_back(uv);
        if (hasColour) out.colours.push_back(colour);
        vertexOf[k] = nv;
        break;
      }
      if (out.sourceCoord[v] == c.coord && sameBits(out.normals[v], n) && (!hasUv || sameBits(out.uvs[v], uv)) &&
          (!hasColour || sameBits(out.colours[v], colour))) {
        vertexOf[k] = v;
        break;
      }
    }
  }
  out.indices.resize(tri.size());
  for (size_t i = 0; i < tri.size(); ++i) out.indices[i] = vertexOf[tri[i]];
  return out;
}

std::vector<glm::dvec2> defaultTexCoords(const std::vector<glm::dvec3>& coords) {
  std::vector<glm::dvec2> uv(coords.size(), glm::dvec2(0.0));
  if (coords.empty()) return uv;
  glm::dvec3 lo = coords[0], hi = coords[0];
  for (const glm::dvec3& p : coords) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::dvec3 size = hi - lo;
  // the longest side gives s, the next t; ties prefer X, then Y, then Z (stable sort)
  int axes[3] = {0, 1, 2};
  std::stable_sort(axes, axes + 3, [&](int a, int b) { return size[a] > size[b]; });
  const int s = axes[0], t = axes[1];
  if (!(size[s] > 0)) return uv;
  for (size_t i = 0; i < coords.size(); ++i)
    uv[i] = {(coords[i][s] - lo[s]) / size[s], (coords[i][t] - lo[t]) / size[s]};
  return uv;
}

}  // namespace hanim::x3d::detail
