// X3D's Box, Sphere, Cylinder and Cone (ISO/IEC 19775-1, 13.3), tessellated with X3D's axes,
// defaults and texture mapping:
// - Box: each face carries the whole texture, upright seen from outside with +Y up; the top is
//   upright seen from above with -Z up, the bottom seen from below with +Z up.
// - Sphere, Cylinder and Cone sides: s wraps counter-clockwise seen from above, from s = 0 at the
//   back (-Z) through -X (0.25), the front +Z (0.5) and +X (0.75); t runs 0 (bottom) .. 1 (top).
//   So a point at angle theta = 2 pi s lies in direction (-sin theta, 0, -cos theta).
// - Caps: a circle cut from the unit texture square; the top is upright when the top is tilted
//   toward +Z (t = 0.5 - z / 2r), the bottom when the top is tilted toward -Z (t = 0.5 + z / 2r).
// Hard edges (box edges, cap rims, the seam in s, the pole and apex) are split vertices.
#include "converters/x3d2ogre/geometry.h"

#include <algorithm>
#include <cmath>

namespace hanim::x3d {
namespace {

bool positive(double v) { return std::isfinite(v) && v > 0; }

struct Builder {
  TriangleMesh m;
  uint32_t add(glm::dvec3 p, glm::dvec3 n, glm::dvec2 uv) {
    m.positions.push_back(p);
    m.normals.push_back(n);
    m.uvs.push_back(uv);
    m.sourceCoord.push_back(-1);
    return static_cast<uint32_t>(m.positions.size() - 1);
  }
  void triangle(uint32_t a, uint32_t b, uint32_t c) { m.indices.insert(m.indices.end(), {a, b, c}); }
};

// Direction around the Y axis at texture coordinate s (see the file comment).
glm::dvec3 around(double s) {
  const double theta = 2 * M_PI * s;
  return {-std::sin(theta), 0.0, -std::cos(theta)};
}

// A disc of `segments` rim vertices at height y; `up` says which way it faces (+Y top, -Y bottom).
void cap(Builder& b, double radius, double y, bool up, int segments) {
  const glm::dvec3 n(0, up ? 1 : -1, 0);
  const uint32_t centre = b.add({0, y, 0}, n, {0.5, 0.5});
  const uint32_t first = static_cast<uint32_t>(b.m.positions.size());
  for (int j = 0; j < segments; ++j) {
    const glm::dvec3 d = around(static_cast<double>(j) / segments);
    const glm::dvec3 p(radius * d.x, y, radius * d.z);
    b.add(p, n, {0.5 + d.x / 2, up ? 0.5 - d.z / 2 : 0.5 + d.z / 2});
  }
  for (int j = 0; j < segments; ++j) {
    const uint32_t a = first + j, c = first + (j + 1) % segments;
    // increasing s runs counter-clockwise seen from above, clockwise seen from below
    if (up)
      b.triangle(centre, a, c);
    else
      b.triangle(centre, c, a);
  }
}

}  // namespace

TriangleMesh box(glm::dvec3 size) {
  Builder b;
  if (!positive(size.x) || !positive(size.y) || !positive(size.z)) return b.m;
  const glm::dvec3 h = size / 2.0;
  // outward normal, the direction s grows in and the one t grows in; right x up = normal, so
  // (0,0) (1,0) (1,1) (0,1) is counter-clockwise seen from outside
  struct Face {
    glm::dvec3 n, right, up;
  };
  const Face faces[6] = {
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // front
      {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // back
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // right
      {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // left
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // top: seen from above, -Z up
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // bottom: seen from below, +Z up
  };
  const glm::dvec2 st[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const Face& f : faces) {
    uint32_t v[4];
    for (int k = 0; k < 4; ++k)
      v[k] = b.add(h * (f.n + (2 * st[k].x - 1) * f.right + (2 * st[k].y - 1) * f.up), f.n, st[k]);
    b.triangle(v[0], v[1], v[2]);
    b.triangle(v[0], v[2], v[3]);
  }
  return b.m;
}

TriangleMesh sphere(double radius, int segments) {
  Builder b;
  if (!positive(radius)) return b.m;
  const int S = std::max(3, segments), R = std::max(2, S / 2);
  // rings 1 .. R-1 between the poles, S + 1 columns each (the seam at s = 0 and 1 is split)
  auto ring = [&](int i, int j) { return static_cast<uint32_t>((i - 1) * (S + 1) + j); };
  for (int i = 1; i < R; ++i) {
    const double t = static_cast<double>(i) / R, phi = M_PI * t;
    for (int j = 0; j <= S; ++j) {
      const double s = static_cast<double>(j) / S;
      const glm::dvec3 d = around(s);
      const glm::dvec3 n(std::sin(phi) * d.x, -std::cos(phi), std::sin(phi) * d.z);
      b.add(radius * n, n, {s, t});
    }
  }
  // one pole vertex per segment, at the middle of its s range, so the texture does not twist
  const uint32_t south = static_cast<uint32_t>(b.m.positions.size());
  for (int j = 0; j < S; ++j) b.add({0, -radius, 0}, {0, -1, 0}, {(j + 0.5) / S, 0});
  const uint32_t north = static_cast<uint32_t>(b.m.positions.size());
  for (int j = 0; j < S; ++j) b.add({0, radius, 0}, {0, 1, 0}, {(j + 0.5) / S, 1});
  for (int j = 0; j < S; ++j) {
    b.triangle(south + j, ring(1, j + 1), ring(1, j));
    for (int i = 1; i + 1 < R; ++i) {
      b.triangle(ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
      b.triangle(ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
    }
    b.triangle(ring(R - 1, j), ring(R - 1, j + 1), north + j);
  }
  return b.m;
}

TriangleMesh cylinder(double radius, double height, bool top, bool bottom, bool side, int segments) {
  Builder b;
  if (!positive(radius) || !positive(height)) return b.m;
  const int S = std::max(3, segments);
  const double y = height / 2;
  if (side) {
    const uint32_t first = static_cast<uint32_t>(b.m.positions.size());
    for (int j = 0; j <= S; ++j) {
      const double s = static_cast<double>(j) / S;
      const glm::dvec3 d = around(s);
      b.add({radius * d.x, -y, radius * d.z}, d, {s, 0});
      b.add({radius * d.x, y, radius * d.z}, d, {s, 1});
    }
    for (int j = 0; j < S; ++j) {
      const uint32_t lo = first + 2 * j, hi = lo + 1, lo2 = lo + 2, hi2 = lo + 3;
      b.triangle(lo, lo2, hi2);
      b.triangle(lo, hi2, hi);
    }
  }
  if (top) cap(b, radius, y, true, S);
  if (bottom) cap(b, radius, -y, false, S);
  return b.m;
}

TriangleMesh cone(double bottomRadius, double height, bool bottom, bool side, int segments) {
  Builder b;
  if (!positive(bottomRadius) || !positive(height)) return b.m;
  const int S = std::max(3, segments);
  const double y = height / 2;
  if (side) {
    // the slant's outward normal is perpendicular to (-r d, h): (h d, r), normalised
    auto slantNormal = [&](const glm::dvec3& d) { return glm::normalize(height * d + glm::dvec3(0, bottomRadius, 0)); };
    const uint32_t rim = static_cast<uint32_t>(b.m.positions.size());
    for (int j = 0; j <= S; ++j) {
      const double s = static_cast<double>(j) / S;
      const glm::dvec3 d = around(s);
      b.add({bottomRadius * d.x, -y, bottomRadius * d.z}, slantNormal(d), {s, 0});
    }
    // one apex per segment, with the normal of the segment's middle (the apex has no single one)
    const uint32_t apex = static_cast<uint32_t>(b.m.positions.size());
    for (int j = 0; j < S; ++j) b.add({0, y, 0}, slantNormal(around((j + 0.5) / S)), {(j + 0.5) / S, 1});
    for (int j = 0; j < S; ++j) b.triangle(rim + j, rim + j + 1, apex + j);
  }
  if (bottom) cap(b, bottomRadius, -y, false, S);
  return b.m;
}

}  // namespace hanim::x3d
