// Ear clipping (converters/ear_clip.cpp): concave polygons, planes other than XY, collinear and
// degenerate input, and big polygons that must not hang.
#include "converters/x3d2ogre/geometry.h"
#include "tests/converters/x3d2ogre/geometry_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace hanim::x3d;
using namespace geomtest;

namespace {

std::vector<glm::dvec3> lift(const std::vector<glm::dvec2>& p) {
  std::vector<glm::dvec3> out;
  for (const auto& q : p) out.push_back({q.x, q.y, 0});
  return out;
}

double cross2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// n-2 triangles, each counter-clockwise with positive area, areas adding up to the shoelace
// area, and each triangle's centroid inside the polygon (so none lies in a notch).
void expectValidTriangulation(const std::vector<glm::dvec2>& poly, const std::vector<uint32_t>& tri) {
  ASSERT_EQ(tri.size(), 3 * (poly.size() - 2));
  double sum2 = 0;
  for (size_t t = 0; t < tri.size(); t += 3) {
    const glm::dvec2 a = poly[tri[t]], b = poly[tri[t + 1]], c = poly[tri[t + 2]];
    const double c2 = cross2(a, b, c);
    EXPECT_GT(c2, 0.0) << "triangle " << t / 3 << " is not counter-clockwise";
    sum2 += c2;
    EXPECT_TRUE(insidePolygon(poly, (a + b + c) / 3.0)) << "triangle " << t / 3 << " lies outside";
  }
  EXPECT_NEAR(sum2, shoelace2(poly), 1e-9 * std::abs(shoelace2(poly)));
}

// The L: a 2x2 square without its top-right 1x1 quarter; reflex vertex at (1,1).
// Shoelace: 0 + (2*1-2*0) + (2*1-1*1) + (1*2-1*1) + (1*2-0*2) + 0 = 2+1+1+2 = 6 -> area 3.
const std::vector<glm::dvec2> kL = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};

}  // namespace

TEST(EarClip, ConcaveLShapedHexagon) {
  EXPECT_DOUBLE_EQ(shoelace2(kL), 6.0);  // the hand-worked sum above
  const std::vector<uint32_t> tri = earClip(lift(kL));
  EXPECT_EQ(tri.size(), 12u);  // 6 - 2 = 4 triangles
  expectValidTriangulation(kL, tri);
  // the diagonal (0,0)-(1,1)... whatever was chosen, no triangle may contain the notch (1.5, 1.5)
  for (size_t t = 0; t < tri.size(); t += 3) {
    const std::vector<glm::dvec2> tr = {kL[tri[t]], kL[tri[t + 1]], kL[tri[t + 2]]};
    EXPECT_FALSE(insidePolygon(tr, {1.5, 1.5}));
  }
}

TEST(EarClip, EveryStartingVertexWorks) {
  // the same L with its vertex list rotated: the reflex vertex in every position
  for (size_t r = 0; r < kL.size(); ++r) {
    std::vector<glm::dvec2> p;
    for (size_t i = 0; i < kL.size(); ++i) p.push_back(kL[(i + r) % kL.size()]);
    expectValidTriangulation(p, earClip(lift(p)));
  }
}

TEST(EarClip, ConcaveQuadInEveryRotation) {
  // A dart: (1, 0.5) is reflex (cross of (2,0)->(1,.5)->(0,2) = (-1)(2) - (.5)(-2) = -1), so only
  // the diagonal from it to (0,0) works. Shoelace: 0 + (2*.5 - 1*0) + (1*2 - 0*.5) + 0 = 3.
  const std::vector<glm::dvec2> dart = {{0, 0}, {2, 0}, {1, 0.5}, {0, 2}};
  EXPECT_DOUBLE_EQ(shoelace2(dart), 3.0);
  for (size_t r = 0; r < 4; ++r) {
    std::vector<glm::dvec2> p;
    for (size_t i = 0; i < 4; ++i) p.push_back(dart[(i + r) % 4]);
    expectValidTriangulation(p, earClip(lift(p)));
  }
  // a convex quad splits along its shorter diagonal: here 1-3 (length 1) rather than 0-2 (length 3)
  const std::vector<uint32_t> kite = earClip({{0, 0, 0}, {1.5, -0.5, 0}, {3, 0, 0}, {1.5, 0.5, 0}});
  EXPECT_EQ(kite, (std::vector<uint32_t>{1, 2, 3, 1, 3, 0}));
  // a bow tie is not a polygon; it must still come back without harm
  for (uint32_t i : earClip({{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}})) EXPECT_LT(i, 4u);
}

TEST(EarClip, ClockwiseInputComesOutCounterClockwiseAboutItsNewellNormal) {
  std::vector<glm::dvec3> p = lift(kL);
  std::reverse(p.begin(), p.end());
  const PolygonTriangulation t = triangulatePolygon(p);
  // Newell normal of a clockwise (seen from +Z) polygon: -Z, length twice the area 3
  EXPECT_NEAR(t.normal.z, -6.0, 1e-12);
  ASSERT_EQ(t.indices.size(), 12u);
  double area = 0;
  for (size_t i = 0; i < t.indices.size(); i += 3) {
    const glm::dvec3 c = glm::cross(p[t.indices[i + 1]] - p[t.indices[i]], p[t.indices[i + 2]] - p[t.indices[i]]);
    EXPECT_LT(c.z, 0.0);  // counter-clockwise about -Z
    area += glm::length(c) / 2;
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(EarClip, TiltedPlane) {
  // The L rotated 60 degrees about X and moved: the projection must not change the triangulation.
  const double c = std::cos(kPi / 3), s = std::sin(kPi / 3);
  std::vector<glm::dvec3> p;
  for (const auto& q : kL) p.push_back({q.x + 5, q.y * c + 1, q.y * s - 2});
  const std::vector<uint32_t> tri = earClip(p);
  expectValidTriangulation(kL, tri);  // indices judged in the original plane
}

TEST(EarClip, CollinearVerticesGiveNoSlivers) {
  // a 2x2 square with a vertex in the middle of every edge: 8 vertices, 6 triangles, area 4
  const std::vector<glm::dvec2> p = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  const std::vector<uint32_t> tri = earClip(lift(p));
  expectValidTriangulation(p, tri);
}

TEST(EarClip, DegenerateInputGivesNothing) {
  EXPECT_TRUE(earClip({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}).empty());  // all collinear
  EXPECT_TRUE(earClip({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}).empty());             // one point
  EXPECT_TRUE(earClip({{0, 0, 0}, {1, 0, 0}}).empty());                        // two vertices
  EXPECT_TRUE(triangulatePolygon({{0, 0, 0}, {NAN, 0, 0}, {0, 1, 0}, {1, 1, 0}}).degenerate);
  EXPECT_FALSE(triangulatePolygon(lift(kL)).degenerate);
}

TEST(EarClip, TenThousandVertexStarDoesNotHang) {
  // A star-shaped (hence simple) polygon with random radii: about half its vertices are reflex.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  const size_t n = 10000;
  std::vector<glm::dvec2> p;
  for (size_t i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    const double r = radius(rng);
    p.push_back({r * std::cos(a), r * std::sin(a)});
  }
  const double t0 = threadSeconds();
  const PolygonTriangulation t = triangulatePolygon(lift(p));
  const double seconds = threadSeconds() - t0;  // CPU time
  EXPECT_LT(seconds, 2.0);
  EXPECT_FALSE(t.fanFallback);
  // centroid checks on 10k triangles would be quadratic in the test; check count, orientation, area
  ASSERT_EQ(t.indices.size(), 3 * (n - 2));
  double sum2 = 0;
  for (size_t i = 0; i < t.indices.size(); i += 3) {
    const double c = cross2(p[t.indices[i]], p[t.indices[i + 1]], p[t.indices[i + 2]]);
    EXPECT_GT(c, 0.0);
    sum2 += c;
  }
  EXPECT_NEAR(sum2, shoelace2(p), 1e-9);
}

TEST(EarClip, SelfIntersectingGarbageTerminates) {
  // 10,000 random points in random order: not a simple polygon at all. It must come back quickly
  // with triangles that only use the polygon's vertices.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<glm::dvec3> p;
  for (int i = 0; i < 10000; ++i) p.push_back({u(rng), u(rng), 0.01 * u(rng)});
  const double t0 = threadSeconds();
  const PolygonTriangulation t = triangulatePolygon(p);
  const double seconds = threadSeconds() - t0;  // CPU time
  EXPECT_LT(seconds, 3.0);
  EXPECT_LE(t.indices.size(), 3 * (p.size() - 2));
  EXPECT_GT(t.indices.size(), 0u);
  for (uint32_t i : t.indices) EXPECT_LT(i, p.size());
}
