// Checks shared by the geometry tests (x3d_geometry.h). Written independently of the code under
// test: plain cross products, shoelace areas and even-odd point-in-polygon.
#pragma once

#include "converters/x3d2ogre/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
#include <string>
#include <vector>

namespace geomtest {

constexpr double kPi = 3.14159265358979323846;

/// CPU seconds used by this thread so far: timing checks that other jobs on the machine do not
/// disturb (wall-clock time would be flaky on a loaded machine).
inline double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

inline glm::dvec3 triangleCross(const hanim::x3d::TriangleMesh& m, size_t t) {
  const glm::dvec3& a = m.positions[m.indices[3 * t]];
  const glm::dvec3& b = m.positions[m.indices[3 * t + 1]];
  const glm::dvec3& c = m.positions[m.indices[3 * t + 2]];
  return glm::cross(b - a, c - a);
}

inline double totalArea(const hanim::x3d::TriangleMesh& m) {
  double a = 0;
  for (size_t t = 0; t < m.indices.size() / 3; ++t) a += glm::length(triangleCross(m, t)) / 2;
  return a;
}

/// Every array has one entry per vertex, every index is in range, 3 indices per triangle, normals
/// are unit length.
inline void expectWellFormed(const hanim::x3d::TriangleMesh& m) {
  const size_t n = m.positions.size();
  EXPECT_EQ(m.normals.size(), n);
  EXPECT_EQ(m.sourceCoord.size(), n);
  EXPECT_TRUE(m.uvs.empty() || m.uvs.size() == n);
  EXPECT_TRUE(m.colours.empty() || m.colours.size() == n);
  EXPECT_EQ(m.indices.size() % 3, 0u);
  for (uint32_t i : m.indices) EXPECT_LT(i, n);
  for (const glm::dvec3& v : m.normals) EXPECT_NEAR(glm::length(v), 1.0, 1e-12);
}

/// Counter-clockwise seen from the front: each triangle's geometric normal points the way its
/// vertex normals do.
inline void expectFrontFacing(const hanim::x3d::TriangleMesh& m) {
  for (size_t t = 0; t < m.indices.size() / 3; ++t) {
    const glm::dvec3 n =
        m.normals[m.indices[3 * t]] + m.normals[m.indices[3 * t + 1]] + m.normals[m.indices[3 * t + 2]];
    EXPECT_GT(glm::dot(triangleCross(m, t), n), 0.0) << "triangle " << t;
  }
}

inline size_t countRule(const hanim::Diagnostics& d, const std::string& rule) {
  size_t n = 0;
  for (const auto& x : d.items) n += x.rule == rule;
  return n;
}

/// Shoelace formula, twice the signed area, in the XY plane.
inline double shoelace2(const std::vector<glm::dvec2>& p) {
  double s = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const glm::dvec2 &a = p[i], &b = p[(i + 1) % p.size()];
    s += a.x * b.y - b.x * a.y;
  }
  return s;
}

/// Even-odd rule (strictly inside for points not on the boundary).
inline bool insidePolygon(const std::vector<glm::dvec2>& p, glm::dvec2 q) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if ((p[i].y > q.y) != (p[j].y > q.y) && q.x < (p[j].x - p[i].x) * (q.y - p[i].y) / (p[j].y - p[i].y) + p[i].x)
      in = !in;
  return in;
}

}  // namespace geomtest
