// Box, Sphere, Cylinder, Cone (converters/primitives.cpp): X3D dimensions, axes and defaults,
// outward winding, split hard edges and X3D's primitive texture mapping.
#include "converters/x3d2ogre/geometry.h"
#include "tests/converters/x3d2ogre/geometry_test_support.h"

#include <gtest/gtest.h>

using namespace hanim::x3d;
using namespace geomtest;

namespace {

glm::dvec3 lo(const TriangleMesh& m) {
  glm::dvec3 r(INFINITY);
  for (const auto& p : m.positions) r = glm::min(r, p);
  return r;
}
glm::dvec3 hi(const TriangleMesh& m) {
  glm::dvec3 r(-INFINITY);
  for (const auto& p : m.positions) r = glm::max(r, p);
  return r;
}

// The vertex at `p` with normal `n` (there is exactly one on a primitive), or -1.
int find(const TriangleMesh& m, glm::dvec3 p, glm::dvec3 n) {
  int found = -1;
  for (size_t v = 0; v < m.positions.size(); ++v)
    if (glm::length(m.positions[v] - p) < 1e-12 && glm::length(m.normals[v] - n) < 1e-12) {
      EXPECT_EQ(found, -1) << "two vertices at the same place with the same normal";
      found = static_cast<int>(v);
    }
  return found;
}

// Every triangle faces outward from the Y axis / origin: its geometric normal agrees with its
// vertex normals, and all primitives are convex so it also points away from the centre.
void expectOutward(const TriangleMesh& m) {
  expectWellFormed(m);
  expectFrontFacing(m);
  for (size_t t = 0; t < m.indices.size() / 3; ++t) {
    const glm::dvec3 c =
        (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] + m.positions[m.indices[3 * t + 2]]) / 3.0;
    EXPECT_GT(glm::dot(triangleCross(m, t), c), 0.0) << "triangle " << t;
  }
  for (int32_t s : m.sourceCoord) EXPECT_EQ(s, -1);
  EXPECT_TRUE(m.colours.empty());
  EXPECT_EQ(m.uvs.size(), m.positions.size());
}

}  // namespace

TEST(Box, DefaultIsTwoMetreCube) {
  const TriangleMesh m = box();
  expectOutward(m);
  EXPECT_EQ(m.positions.size(), 24u);  // 6 faces x 4 corners (hard edges split)
  EXPECT_EQ(m.indices.size(), 36u);    // 12 triangles
  EXPECT_EQ(lo(m), glm::dvec3(-1, -1, -1));
  EXPECT_EQ(hi(m), glm::dvec3(1, 1, 1));
  EXPECT_NEAR(totalArea(m), 24.0, 1e-12);  // 6 x 2 x 2
  for (const auto& n : m.normals) EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0);
}

TEST(Box, SizeIsTheFullExtent) {
  const TriangleMesh m = box({1, 2, 3});
  expectOutward(m);
  EXPECT_EQ(lo(m), glm::dvec3(-0.5, -1, -1.5));
  EXPECT_EQ(hi(m), glm::dvec3(0.5, 1, 1.5));
  EXPECT_NEAR(totalArea(m), 2 * (1 * 2 + 2 * 3 + 1 * 3), 1e-12);  // 22
}

TEST(Box, TextureMappingFollowsX3D) {
  const TriangleMesh m = box();
  // front (+Z), upright seen from +Z: top right corner (1,1,1) is (1,1)
  EXPECT_EQ(m.uvs[find(m, {1, 1, 1}, {0, 0, 1})], glm::dvec2(1, 1));
  EXPECT_EQ(m.uvs[find(m, {-1, -1, 1}, {0, 0, 1})], glm::dvec2(0, 0));
  // back (-Z), upright seen from -Z: there +X is on the left, so (1,-1,-1) is (0,0)
  EXPECT_EQ(m.uvs[find(m, {1, -1, -1}, {0, 0, -1})], glm::dvec2(0, 0));
  // right (+X), seen from +X: -Z is on the right, so (1,1,-1) is (1,1)
  EXPECT_EQ(m.uvs[find(m, {1, 1, -1}, {1, 0, 0})], glm::dvec2(1, 1));
  // left (-X), seen from -X: +Z is on the right, so (-1,1,1) is (1,1)
  EXPECT_EQ(m.uvs[find(m, {-1, 1, 1}, {-1, 0, 0})], glm::dvec2(1, 1));
  // top (+Y) seen from above with -Z up: (-1,1,-1) is the top left (0,1)
  EXPECT_EQ(m.uvs[find(m, {-1, 1, -1}, {0, 1, 0})], glm::dvec2(0, 1));
  // bottom (-Y) seen from below with +Z up: (-1,-1,1) is the top left (0,1)
  EXPECT_EQ(m.uvs[find(m, {-1, -1, 1}, {0, -1, 0})], glm::dvec2(0, 1));
}

TEST(Box, InvalidSizeGivesNothing) {
  EXPECT_TRUE(box({0, 1, 1}).positions.empty());
  EXPECT_TRUE(box({1, -1, 1}).positions.empty());
  EXPECT_TRUE(box({1, 1, NAN}).indices.empty());
}

TEST(Sphere, EveryVertexAtTheRadiusWithNormalPositionOverRadius) {
  const double r = 2.5;
  const TriangleMesh m = sphere(r);
  expectOutward(m);
  // 32 segments, 16 rings: 15 inner rings x 33 columns (seam split) + 2 x 32 pole vertices
  EXPECT_EQ(m.positions.size(), 15u * 33 + 64);  // 559
  EXPECT_EQ(m.indices.size() / 3, 32u * 30);     // 2 x 32 cap + 14 x 32 x 2 band triangles = 960
  for (size_t v = 0; v < m.positions.size(); ++v) {
    EXPECT_NEAR(glm::length(m.positions[v]), r, 1e-12);
    EXPECT_NEAR(glm::length(m.normals[v] - m.positions[v] / r), 0.0, 1e-12);
  }
  EXPECT_NEAR(lo(m).y, -r, 1e-15);
  EXPECT_NEAR(hi(m).y, r, 1e-15);
}

TEST(Sphere, TextureWrapsFromTheBack) {
  // s = 0 at the back (-Z), 0.25 at -X, 0.5 at the front (+Z), 0.75 at +X; t = 0.5 on the equator
  const TriangleMesh m = sphere(1.0, 8);  // 8 segments, 4 rings: ring 2 is the equator
  auto at = [&](glm::dvec2 uv) {
    for (size_t v = 0; v < m.positions.size(); ++v)
      if (glm::length(m.uvs[v] - uv) < 1e-12) return m.positions[v];
    ADD_FAILURE() << "no vertex with uv " << uv.x << " " << uv.y;
    return glm::dvec3(NAN);
  };
  EXPECT_NEAR(glm::length(at({0.0, 0.5}) - glm::dvec3(0, 0, -1)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(at({1.0, 0.5}) - glm::dvec3(0, 0, -1)), 0.0, 1e-12);  // the seam, split
  EXPECT_NEAR(glm::length(at({0.25, 0.5}) - glm::dvec3(-1, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(at({0.5, 0.5}) - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(at({0.75, 0.5}) - glm::dvec3(1, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(at({0.0625, 1.0}) - glm::dvec3(0, 1, 0)), 0.0, 1e-12);  // pole of segment 0
  EXPECT_EQ(m.positions.size(), 3u * 9 + 16);
}

TEST(Sphere, FewSegmentsAreClampedAndBadRadiusGivesNothing) {
  const TriangleMesh m = sphere(1.0, 1);  // taken as 3 segments, 2 rings: an equator and 2 poles
  expectOutward(m);
  EXPECT_EQ(m.positions.size(), 4u + 6);
  EXPECT_EQ(m.indices.size() / 3, 6u);
  EXPECT_TRUE(sphere(0.0).positions.empty());
  EXPECT_TRUE(sphere(-1.0).positions.empty());
}

TEST(Cylinder, DimensionsCapsAndArea) {
  const double r = 0.5, h = 3.0;
  const int S = 32;
  const TriangleMesh m = cylinder(r, h, true, true, true, S);
  expectOutward(m);
  EXPECT_EQ(m.positions.size(), 4u * S + 4);  // side 2 x 33, caps 2 x (1 + 32)
  EXPECT_EQ(m.indices.size() / 3, 4u * S);    // side 2 x 32, caps 2 x 32
  EXPECT_NEAR(lo(m).y, -1.5, 1e-15);
  EXPECT_NEAR(hi(m).y, 1.5, 1e-15);
  size_t top = 0, bottom = 0;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    const glm::dvec3 p = m.positions[v], n = m.normals[v];
    const double radial = std::hypot(p.x, p.z);
    if (n.y == 1.0) {
      ++top;
      EXPECT_EQ(p.y, 1.5);
    } else if (n.y == -1.0) {
      ++bottom;
      EXPECT_EQ(p.y, -1.5);
    } else {  // side: on the radius, normal radial
      EXPECT_NEAR(radial, r, 1e-15);
      EXPECT_NEAR(glm::length(n - glm::dvec3(p.x, 0, p.z) / r), 0.0, 1e-12);
    }
  }
  EXPECT_EQ(top, 33u);
  EXPECT_EQ(bottom, 33u);
  // area of the inscribed prism: side S chords of 2 r sin(pi/S) times h, caps 2 x S triangles of
  // (1/2) r^2 sin(2 pi / S)
  const double side = S * 2 * r * std::sin(kPi / S) * h, caps = 2 * S * 0.5 * r * r * std::sin(2 * kPi / S);
  EXPECT_NEAR(totalArea(m), side + caps, 1e-12);
}

TEST(Cylinder, PartsCanBeSwitchedOff) {
  const TriangleMesh noTop = cylinder(1, 2, false, true, true, 32);
  expectOutward(noTop);
  EXPECT_EQ(noTop.positions.size(), 132u - 33);
  EXPECT_EQ(noTop.indices.size() / 3, 128u - 32);
  const TriangleMesh capsOnly = cylinder(1, 2, true, true, false, 32);
  EXPECT_EQ(capsOnly.positions.size(), 66u);
  EXPECT_TRUE(cylinder(1, 2, false, false, false, 32).positions.empty());
  EXPECT_TRUE(cylinder(0, 2).positions.empty());
}

TEST(Cylinder, CapTextureMapping) {
  // top: upright when tilted toward +Z, so the back (0, 1, -1) is at the top of the image (0.5, 1);
  // bottom: upright when the top is tilted toward -Z, so its front (0, -1, 1) is (0.5, 1)
  const TriangleMesh m = cylinder();
  EXPECT_NEAR(glm::length(m.uvs[find(m, {0, 1, -1}, {0, 1, 0})] - glm::dvec2(0.5, 1)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(m.uvs[find(m, {0, -1, 1}, {0, -1, 0})] - glm::dvec2(0.5, 1)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(m.uvs[find(m, {1, 1, 0}, {0, 1, 0})] - glm::dvec2(1, 0.5)), 0.0, 1e-12);
  // side: the front (+Z) at s = 0.5
  EXPECT_NEAR(glm::length(m.uvs[find(m, {0, 1, 1}, {0, 0, 1})] - glm::dvec2(0.5, 1)), 0.0, 1e-12);
}

TEST(Cone, ApexUpBaseDownSlantNormals) {
  const double r = 1.0, h = 2.0;
  const TriangleMesh m = cone(r, h);
  expectOutward(m);
  EXPECT_EQ(m.positions.size(), 3u * 32 + 2);  // rim 33 + apex 32 + bottom 1 + 32
  EXPECT_EQ(m.indices.size() / 3, 64u);
  EXPECT_NEAR(lo(m).y, -1.0, 1e-15);
  EXPECT_NEAR(hi(m).y, 1.0, 1e-15);
  // the slant rises 2 over a run of 1: its normal is (2 radial + 1 up) / sqrt(5)
  for (size_t v = 0; v < m.positions.size(); ++v) {
    const glm::dvec3 p = m.positions[v], n = m.normals[v];
    if (n.y == -1.0) continue;  // bottom cap
    EXPECT_NEAR(n.y, 1 / std::sqrt(5.0), 1e-12);
    EXPECT_NEAR(std::hypot(n.x, n.z), 2 / std::sqrt(5.0), 1e-12);
    if (p.y < 0) {
      EXPECT_NEAR(std::hypot(p.x, p.z), r, 1e-15);
    } else {
      EXPECT_EQ(p, glm::dvec3(0, 1, 0));
    }
  }
  // side area: S triangles with base chord 2 r sin(pi/S) and slant height to the chord's middle
  // sqrt(h^2 + (r cos(pi/S))^2); bottom S triangles of (1/2) r^2 sin(2 pi / S)
  const int S = 32;
  const double chord = 2 * r * std::sin(kPi / S), apothem = r * std::cos(kPi / S);
  const double side = S * 0.5 * chord * std::sqrt(h * h + apothem * apothem);
  const double bottom = S * 0.5 * r * r * std::sin(2 * kPi / S);
  EXPECT_NEAR(totalArea(m), side + bottom, 1e-12);
}

TEST(Cone, PartsAndBadInput) {
  EXPECT_EQ(cone(1, 2, false, true, 32).positions.size(), 65u);
  EXPECT_EQ(cone(1, 2, true, false, 32).indices.size() / 3, 32u);
  EXPECT_TRUE(cone(1, 2, false, false).positions.empty());
  EXPECT_TRUE(cone(1, -2).positions.empty());
}
