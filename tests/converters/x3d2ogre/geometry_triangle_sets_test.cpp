// IndexedTriangleSet, TriangleSet, IndexedTriangleStripSet and IndexedTriangleFanSet
// (converters/x3d_geometry.cpp): index conventions, alternating strip winding, normals and
// per-triangle attributes, and the warnings.
#include "converters/x3d2ogre/geometry.h"
#include "tests/converters/x3d2ogre/geometry_test_support.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::x3d;
using namespace geomtest;

namespace {

const GeometryPlace kPlace{"strip.x3d", 3, 14};

// 2 - 3
// | \ |
// 0 - 1     the unit square's corners, z = 0
PolygonInput squareCorners() {
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  return in;
}

}  // namespace

TEST(IndexedTriangleSet, TwoTrianglesShareTheirVertices) {
  PolygonInput in = squareCorners();
  in.coordIndex = {0, 1, 2, 2, 1, 3};
  Diagnostics d;
  const TriangleMesh m = indexedTriangleSet(in, kPlace, d);
  EXPECT_TRUE(d.items.empty()) << d.format();
  expectWellFormed(m);
  expectFrontFacing(m);
  EXPECT_EQ(m.positions.size(), 4u);  // normalPerVertex TRUE: smooth, coplanar -> one normal each
  EXPECT_NEAR(totalArea(m), 1.0, 1e-15);
  for (const auto& n : m.normals) EXPECT_NEAR(n.z, 1.0, 1e-15);
}

TEST(IndexedTriangleSet, PerVertexNormalsAreSmoothEvenWithoutCreaseAngle) {
  // A = O X Y (normal +Z) and B = O Y Z (normal (0,1,0) x (0,0,1) = +X) share O and Y. Corner
  // angles: 90 degrees at O in both, 45 degrees at Y in both, so both shared normals are the
  // equal-weight mean (1,0,1)/sqrt(2) — with the default creaseAngle 0, which only IndexedFaceSet uses.
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  in.coordIndex = {0, 1, 2, 0, 2, 3};
  Diagnostics d;
  const TriangleMesh m = indexedTriangleSet(in, kPlace, d);
  ASSERT_EQ(m.positions.size(), 4u);
  for (size_t v = 0; v < 4; ++v) {
    const glm::dvec3 n = m.normals[v];
    if (m.sourceCoord[v] == 0 || m.sourceCoord[v] == 2) {
      EXPECT_NEAR(n.x, std::sqrt(0.5), 1e-12);
      EXPECT_NEAR(n.z, std::sqrt(0.5), 1e-12);
    }
  }
  // normalPerVertex FALSE: flat, the shared vertices split
  in.normalPerVertex = false;
  EXPECT_EQ(indexedTriangleSet(in, kPlace, d).positions.size(), 6u);
}

TEST(IndexedTriangleSet, BadIndexAndLeftoverEntries) {
  PolygonInput in = squareCorners();
  in.coordIndex = {0, 1, 2, 2, 1, 8, 2, 1, 3, 0, 1};  // 8 out of range; 2 entries left over
  Diagnostics d;
  const TriangleMesh m = indexedTriangleSet(in, kPlace, d);
  EXPECT_EQ(m.indices.size(), 6u);
  EXPECT_NEAR(totalArea(m), 1.0, 1e-15);
  EXPECT_EQ(countRule(d, "x3d.geometry.count"), 1u);
  ASSERT_EQ(countRule(d, "x3d.geometry.index"), 1u);
  EXPECT_EQ(d.items[1].format(),
            "strip.x3d:3:14: warning: IndexedTriangleSet: index[5] = 8 is out of range (4 coordinates); triangle 1 "
            "skipped [x3d.geometry.index]");
}

TEST(IndexedTriangleSet, PerTriangleColours) {
  PolygonInput in = squareCorners();
  in.coordIndex = {0, 1, 2, 2, 1, 3};
  in.colorPerVertex = false;
  in.colors = {{1, 0, 0, 1}, {0, 0, 1, 1}};
  Diagnostics d;
  const TriangleMesh m = indexedTriangleSet(in, kPlace, d);
  EXPECT_EQ(m.positions.size(), 6u);  // 1 and 2 appear in red and in blue
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m.colours[m.indices[k]], glm::dvec4(1, 0, 0, 1));
  for (int k = 3; k < 6; ++k) EXPECT_EQ(m.colours[m.indices[k]], glm::dvec4(0, 0, 1, 1));
  // one colour for two triangles: dropped with a warning
  in.colors.pop_back();
  Diagnostics d2;
  EXPECT_TRUE(indexedTriangleSet(in, kPlace, d2).colours.empty());
  EXPECT_EQ(countRule(d2, "x3d.geometry.count"), 1u);
}

TEST(TriangleSet, EveryThreeCoordinatesAreATriangle) {
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {5, 5, 5}};
  in.texCoords = {{0, 0}, {1, 0}, {0, 1}, {0, 1}, {1, 0}, {1, 1}, {0, 0}};
  Diagnostics d;
  const TriangleMesh m = triangleSet(in, kPlace, d);
  EXPECT_EQ(countRule(d, "x3d.geometry.count"), 1u);  // the 7th point is left over
  EXPECT_EQ(m.indices.size(), 6u);
  EXPECT_EQ(m.positions.size(), 6u);  // no index: coincident points stay separate vertices
  EXPECT_NEAR(totalArea(m), 1.0, 1e-15);
  for (size_t v = 0; v < m.positions.size(); ++v) EXPECT_EQ(m.uvs[v], in.texCoords[m.sourceCoord[v]]);
  expectFrontFacing(m);
}

TEST(TriangleSet, CcwFalse) {
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  in.ccw = false;  // clockwise seen from the front: the front is -Z
  Diagnostics d;
  const TriangleMesh m = triangleSet(in, kPlace, d);
  ASSERT_EQ(m.indices.size(), 3u);
  EXPECT_NEAR(triangleCross(m, 0).z, -1.0, 1e-15);
  for (const auto& n : m.normals) EXPECT_NEAR(n.z, -1.0, 1e-15);
}

TEST(IndexedTriangleStripSet, AlternatingWinding) {
  // Strip 0 1 2 3 over the square: triangles (0,1,2) and, wound the other way, (2,1,3).
  // (0,0) (1,0) (0,1): cross = 1*1 - 0*0 = 1 > 0;  (0,1) (1,0) (1,1): (1,-1) x (1,0) = 0 + 1 = 1 > 0.
  PolygonInput in = squareCorners();
  in.coordIndex = {0, 1, 2, 3};
  Diagnostics d;
  const TriangleMesh m = indexedTriangleStripSet(in, kPlace, d);
  EXPECT_TRUE(d.items.empty()) << d.format();
  ASSERT_EQ(m.indices.size(), 6u);
  for (size_t t = 0; t < 2; ++t) EXPECT_NEAR(triangleCross(m, t).z, 1.0, 1e-15);
  EXPECT_EQ(m.sourceCoord[m.indices[3]], 2);
  EXPECT_EQ(m.sourceCoord[m.indices[4]], 1);
  EXPECT_EQ(m.sourceCoord[m.indices[5]], 3);
}

TEST(IndexedTriangleStripSet, SeveralStripsStitchingAndPerTriangleColours) {
  // Strip A = 0 1 2 3: (0,1,2) (2,1,3); strip B = 2 3 4 5: (2,3,4) (4,3,5); strip C = 0 1: too
  // short, warned. Per-triangle colours count the triangles of all strips in order.
  PolygonInput in = squareCorners();
  in.coords.push_back({0, 2, 0});  // 4
  in.coords.push_back({1, 2, 0});  // 5
  in.coordIndex = {0, 1, 2, 3, -1, 2, 3, 4, 5, -1, 0, 1, -1};
  in.colorPerVertex = false;
  in.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}};
  Diagnostics d;
  const TriangleMesh m = indexedTriangleStripSet(in, kPlace, d);
  EXPECT_EQ(countRule(d, "x3d.geometry.face"), 1u) << d.format();
  EXPECT_EQ(d.items.size(), 1u);
  ASSERT_EQ(m.indices.size(), 12u);
  EXPECT_NEAR(totalArea(m), 2.0, 1e-15);
  expectFrontFacing(m);
  for (size_t t = 0; t < 4; ++t) EXPECT_EQ(m.colours[m.indices[3 * t]], in.colors[t]);
  EXPECT_GT(triangleCross(m, 3).z, 0.0);  // B1 = (4,3,5) after the swap: counter-clockwise

  // Stitching inside one strip: (0,1,2), then (2,1,2), (2,2,2), (2,2,3) repeat an index and are
  // dropped without a warning.
  in.coordIndex = {0, 1, 2, 2, 2, 3};
  in.colors.clear();
  Diagnostics d2;
  const TriangleMesh m2 = indexedTriangleStripSet(in, kPlace, d2);
  EXPECT_TRUE(d2.items.empty()) << d2.format();
  EXPECT_EQ(m2.indices.size(), 3u);
}

TEST(IndexedTriangleStripSet, BadIndexDropsOnlyTheTrianglesUsingIt) {
  PolygonInput in = squareCorners();
  in.coords.push_back({0, 2, 0});
  in.coords.push_back({1, 2, 0});
  in.coordIndex = {0, 1, 2, 3, 4, -7};  // -7 is in the last triangle only
  Diagnostics d;
  const TriangleMesh m = indexedTriangleStripSet(in, kPlace, d);
  EXPECT_EQ(m.indices.size(), 9u);
  ASSERT_EQ(countRule(d, "x3d.geometry.index"), 1u);
  EXPECT_NE(d.items[0].message.find("index[5] = -7 is negative"), std::string::npos);
}

TEST(IndexedTriangleFanSet, FanAroundTheFirstIndex) {
  // fan 0 1 3 2: (0,1,3) and (0,3,2), both counter-clockwise
  PolygonInput in = squareCorners();
  in.coordIndex = {0, 1, 3, 2, -1};
  Diagnostics d;
  const TriangleMesh m = indexedTriangleFanSet(in, kPlace, d);
  ASSERT_EQ(m.indices.size(), 6u);
  EXPECT_EQ(m.sourceCoord[m.indices[3]], 0);
  EXPECT_EQ(m.sourceCoord[m.indices[4]], 3);
  for (size_t t = 0; t < 2; ++t) EXPECT_NEAR(triangleCross(m, t).z, 1.0, 1e-15);
}

TEST(TriangleStripSet, StripCountCutsTheCoordinates) {
  // stripCount 4 2 3 over 9 coordinates: strip 0 1 2 3 over the square (2 triangles), a strip of
  // 2 (warned, its 2 coordinates skipped), and 6 7 8 = one triangle 1 unit up in Z.
  PolygonInput in = squareCorners();
  in.coords.insert(in.coords.end(), {{9, 9, 9}, {9, 9, 9}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}});
  in.vertexCount = {4, 2, 3};
  in.colorPerVertex = false;
  in.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};  // one per triangle, in order
  Diagnostics d;
  const TriangleMesh m = triangleStripSet(in, kPlace, d);
  EXPECT_EQ(countRule(d, "x3d.geometry.face"), 1u) << d.format();
  ASSERT_EQ(m.indices.size(), 9u);
  EXPECT_NEAR(totalArea(m), 1.5, 1e-15);
  expectFrontFacing(m);
  EXPECT_EQ(m.sourceCoord[m.indices[6]], 6);
  EXPECT_EQ(m.colours[m.indices[6]], glm::dvec4(0, 0, 1, 1));
  // counts beyond the coordinates: cut with a warning
  in.vertexCount = {4, 2, 3, 5};
  Diagnostics d2;
  EXPECT_EQ(triangleStripSet(in, kPlace, d2).indices.size(), 9u);
  EXPECT_EQ(countRule(d2, "x3d.geometry.count"), 1u);
}

TEST(TriangleFanSet, FanCount) {
  // one fan of 5 around (0,0,0): (0,1,2) (0,2,3) (0,3,4), a unit-square half-disc of 3 triangles
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}};
  in.vertexCount = {5};
  Diagnostics d;
  const TriangleMesh m = triangleFanSet(in, kPlace, d);
  EXPECT_TRUE(d.items.empty()) << d.format();
  ASSERT_EQ(m.indices.size(), 9u);
  // areas 1/2 + 1/2 + 1/2
  EXPECT_NEAR(totalArea(m), 1.5, 1e-15);
  for (size_t t = 0; t < 3; ++t) EXPECT_GT(triangleCross(m, t).z, 0.0);
}
