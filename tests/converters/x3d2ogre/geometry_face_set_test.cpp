// IndexedFaceSet (converters/x3d_geometry.cpp, geometry_builder.cpp): faces, triangulation,
// normals (given, per face, generated with creaseAngle), texture coordinates, colours, winding,
// vertex splitting and the warnings for bad input. Numbers are worked out in the comments.
#include "converters/x3d2ogre/geometry.h"
#include "tests/converters/x3d2ogre/geometry_test_support.h"

#include <gtest/gtest.h>

#include <set>

using namespace hanim;
using namespace hanim::x3d;
using namespace geomtest;

namespace {

const GeometryPlace kPlace{"body.x3d", 42, 7};

PolygonInput unitSquare() {
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  in.coordIndex = {0, 1, 2, 3, -1};
  return in;
}

// A cube of side 2 centred at the origin; each face counter-clockwise seen from outside
// (checked by hand: e.g. right face 5 1 2 6: (5->1) x (1->2) = (0,0,-2) x (0,2,0) = (4,0,0) = +X).
PolygonInput cube() {
  PolygonInput in;
  in.coords = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
  in.coordIndex = {4, 5, 6, 7, -1,   // front +Z
                   1, 0, 3, 2, -1,   // back -Z
                   5, 1, 2, 6, -1,   // right +X
                   0, 4, 7, 3, -1,   // left -X
                   7, 6, 2, 3, -1,   // top +Y
                   0, 1, 5, 4, -1};  // bottom -Y
  return in;
}
const glm::dvec3 kCubeFaceNormals[6] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

}  // namespace

TEST(IndexedFaceSet, UnitSquareIsTwoTriangles) {
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(unitSquare(), kPlace, d);
  EXPECT_TRUE(d.items.empty()) << d.format();
  expectWellFormed(m);
  EXPECT_EQ(m.positions.size(), 4u);  // flat: one normal, so no split
  EXPECT_EQ(m.indices.size(), 6u);
  EXPECT_NEAR(totalArea(m), 1.0, 1e-15);                                          // 2 triangles of 1/2
  for (size_t t = 0; t < 2; ++t) EXPECT_NEAR(triangleCross(m, t).z, 1.0, 1e-15);  // CCW about +Z, area 1/2 each
  for (const auto& n : m.normals) expectNear(n, {0, 0, 1});
  EXPECT_EQ(std::set<int32_t>(m.sourceCoord.begin(), m.sourceCoord.end()), (std::set<int32_t>{0, 1, 2, 3}));
  for (size_t v = 0; v < m.positions.size(); ++v) EXPECT_EQ(m.positions[v], unitSquare().coords[m.sourceCoord[v]]);
  EXPECT_TRUE(m.uvs.empty());
  EXPECT_TRUE(m.colours.empty());
}

TEST(IndexedFaceSet, MissingFinalSeparatorAndRepeatedSeparatorsAreAccepted) {
  PolygonInput in = unitSquare();
  in.coordIndex = {-1, 0, 1, 2, 3};  // a leading -1 (empty face) and no final -1
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_TRUE(d.items.empty()) << d.format();
  EXPECT_EQ(m.indices.size(), 6u);
  EXPECT_NEAR(totalArea(m), 1.0, 1e-15);
}

TEST(IndexedFaceSet, ConcaveFaceIsEarClippedEvenWhenMarkedConvex) {
  // The L hexagon (area 3 by the shoelace formula: 2+1+1+2 = 6, halved) with convex left at its
  // default TRUE, as real files write it: a fan from vertex 0 would cover the notch (1.5, 1.5).
  PolygonInput in;
  in.coords = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  in.coordIndex = {0, 1, 2, 3, 4, 5, -1};
  ASSERT_TRUE(in.convex);
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_EQ(m.indices.size(), 12u);  // 4 triangles
  EXPECT_NEAR(totalArea(m), 3.0, 1e-12);
  const std::vector<glm::dvec2> poly = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (size_t t = 0; t < 4; ++t) {
    EXPECT_GT(triangleCross(m, t).z, 0.0);
    glm::dvec3 c(0.0);
    for (int k = 0; k < 3; ++k) c += m.positions[m.indices[3 * t + k]] / 3.0;
    EXPECT_TRUE(insidePolygon(poly, {c.x, c.y})) << "triangle " << t << " outside the L";
  }
}

TEST(IndexedFaceSet, CubeWithCreaseAngleZeroHasFaceNormals) {
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(cube(), kPlace, d);  // creaseAngle 0 (the default)
  EXPECT_TRUE(d.items.empty()) << d.format();
  expectWellFormed(m);
  expectFrontFacing(m);
  EXPECT_EQ(m.positions.size(), 24u);      // 8 corners x 3 faces each, every face its own normal
  EXPECT_EQ(m.indices.size(), 36u);        // 6 quads x 2 triangles
  EXPECT_NEAR(totalArea(m), 24.0, 1e-12);  // 6 faces of 2x2
  // triangles 2f, 2f+1 come from face f: all their vertices carry that face's normal
  for (size_t t = 0; t < 12; ++t)
    for (int k = 0; k < 3; ++k) expectNear(m.normals[m.indices[3 * t + k]], kCubeFaceNormals[t / 2]);
}

TEST(IndexedFaceSet, CubeWithCreaseAngle16IsSmooth) {
  PolygonInput in = cube();
  in.creaseAngle = 1.6;  // > pi/2: the faces at each corner (pairwise 90 degrees) are smoothed
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  expectWellFormed(m);
  EXPECT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.indices.size(), 36u);
  // three faces, each with corner angle pi/2: (pi/2)(+-X +-Y +-Z) normalised = position / sqrt(3)
  for (size_t v = 0; v < 8; ++v) expectNear(m.normals[v], m.positions[v] / std::sqrt(3.0));
}

TEST(IndexedFaceSet, CreaseAngleExactlyARightAngleSmoothsRightAngles) {
  PolygonInput in = cube();
  in.creaseAngle = kPi / 2;  // "<= creaseAngle": the cube's 90-degree edges are smoothed
  Diagnostics d;
  EXPECT_EQ(indexedFaceSet(in, kPlace, d).positions.size(), 8u);
  in.creaseAngle = kPi / 2 - 0.01;
  EXPECT_EQ(indexedFaceSet(in, kPlace, d).positions.size(), 24u);
}

TEST(IndexedFaceSet, GeneratedNormalsAreAngleWeighted) {
  // Two triangles of equal area 1/2 sharing only coordinate 0 (the origin):
  //   A = O (1,0,0) (0,1,0): normal +Z, angle at O = 90 degrees
  //   B = O (0,1,0) (0,1,1): normal (0,1,0) x (0,1,1) = (1,0,0), angle at O = 45 degrees
  // Angle weighted at O: (pi/4)(1,0,0) + (pi/2)(0,0,1) ~ (1,0,2) / sqrt(5).
  // (Area weighting would give (1,0,1) / sqrt(2), so this tells the two apart.)
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 1}};
  in.coordIndex = {0, 1, 2, -1, 0, 3, 4, -1};
  in.creaseAngle = 1.6;
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  ASSERT_EQ(m.positions.size(), 5u);  // O is shared, with one smoothed normal
  for (size_t v = 0; v < m.positions.size(); ++v) {
    if (m.sourceCoord[v] == 0) expectNear(m.normals[v], glm::dvec3(1, 0, 2) / std::sqrt(5.0));
    if (m.sourceCoord[v] == 1 || m.sourceCoord[v] == 2) expectNear(m.normals[v], {0, 0, 1});
    if (m.sourceCoord[v] == 3 || m.sourceCoord[v] == 4) expectNear(m.normals[v], {1, 0, 0});
  }
}

TEST(IndexedFaceSet, NormalPerVertexFalseGeneratesFaceNormals) {
  PolygonInput in = cube();
  in.normalPerVertex = false;
  in.creaseAngle = 3.0;  // ignored: per-face normals are never smoothed
  Diagnostics d;
  EXPECT_EQ(indexedFaceSet(in, kPlace, d).positions.size(), 24u);
}

TEST(IndexedFaceSet, GivenNormalsPerVertexWithAndWithoutNormalIndex) {
  PolygonInput in = unitSquare();
  in.normals = {{0, 0, 2}, {0, 0.6, 0.8}};  // the first is normalised to (0,0,1)
  in.normalIndex = {0, 0, 1, 1, -1};
  Diagnostics d;
  TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_TRUE(d.items.empty()) << d.format();
  for (size_t v = 0; v < m.positions.size(); ++v)
    expectNear(m.normals[v], m.sourceCoord[v] < 2 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 0.6, 0.8));
  // without normalIndex the coordIndex indexes the normals: 4 normals for 4 coordinates
  in.normals = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  in.normalIndex.clear();
  m = indexedFaceSet(in, kPlace, d);
  for (size_t v = 0; v < m.positions.size(); ++v) expectNear(m.normals[v], in.normals[m.sourceCoord[v]]);
}

TEST(IndexedFaceSet, GivenNormalsPerFace) {
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  in.coordIndex = {0, 1, 2, -1, 0, 2, 3, -1};
  in.normalPerVertex = false;
  in.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  in.normalIndex = {2, 1};  // face 0 -> (1,0,0), face 1 -> (0,1,0)
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_TRUE(d.items.empty()) << d.format();
  EXPECT_EQ(m.positions.size(), 6u);  // the shared diagonal 0-2 is split by the two normals
  for (int k = 0; k < 3; ++k) expectNear(m.normals[m.indices[k]], {1, 0, 0});
  for (int k = 3; k < 6; ++k) expectNear(m.normals[m.indices[k]], {0, 1, 0});
}

TEST(IndexedFaceSet, PerFaceColours) {
  PolygonInput in = cube();
  in.colorPerVertex = false;
  for (int f = 0; f < 6; ++f) in.colors.push_back({f / 10.0, 0.5, 1.0, 1.0});  // colour f for face f
  in.creaseAngle = 1.6;  // smooth normals, but colours still differ per face
  Diagnostics d;
  TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_TRUE(d.items.empty()) << d.format();
  EXPECT_EQ(m.positions.size(), 24u);  // 8 coordinates x 3 colours
  for (size_t t = 0; t < 12; ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.colours[m.indices[3 * t + k]].x, (t / 2) / 10.0);
  // with colorIndex, one entry per face: reversed order
  in.colorIndex = {5, 4, 3, 2, 1, 0};
  m = indexedFaceSet(in, kPlace, d);
  for (size_t t = 0; t < 12; ++t) EXPECT_EQ(m.colours[m.indices[3 * t]].x, (5 - t / 2) / 10.0);
  // per-vertex colours (colorPerVertex true, no colorIndex: coordIndex indexes them)
  in.colorPerVertex = true;
  in.colorIndex.clear();
  in.colors.assign(8, glm::dvec4(1));
  in.colors[6] = {1, 0, 0, 0.5};
  m = indexedFaceSet(in, kPlace, d);
  EXPECT_EQ(m.positions.size(), 8u);
  for (size_t v = 0; v < 8; ++v) EXPECT_EQ(m.colours[v], in.colors[m.sourceCoord[v]]);
}

TEST(IndexedFaceSet, CcwFalseFlipsWinding) {
  // The same square with ccw FALSE: its vertices run clockwise seen from the front, so the front
  // is -Z. Output: normals -Z and triangles counter-clockwise about -Z.
  PolygonInput in = unitSquare();
  in.ccw = false;
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  ASSERT_EQ(m.indices.size(), 6u);
  for (const auto& n : m.normals) expectNear(n, {0, 0, -1});
  for (size_t t = 0; t < 2; ++t) EXPECT_NEAR(triangleCross(m, t).z, -1.0, 1e-15);
  expectFrontFacing(m);
}

TEST(IndexedFaceSet, TexCoordIndexSplitsVerticesAtASeam) {
  // Two unit quads side by side sharing the edge 1-4:
  //   3 4 5
  //   0 1 2
  // Each quad maps the whole texture, so coordinates 1 and 4 get u = 1 in the left quad and u = 0
  // in the right one: 6 coordinates -> 8 vertices, 1 and 4 appearing twice.
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  in.coordIndex = {0, 1, 4, 3, -1, 1, 2, 5, 4, -1};
  in.texCoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  in.texCoordIndex = {0, 1, 2, 3, -1, 0, 1, 2, 3, -1};
  Diagnostics d;
  TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_TRUE(d.items.empty()) << d.format();
  expectWellFormed(m);
  EXPECT_EQ(m.positions.size(), 8u);
  std::multiset<int32_t> sources(m.sourceCoord.begin(), m.sourceCoord.end());
  EXPECT_EQ(sources.count(1), 2u);
  EXPECT_EQ(sources.count(4), 2u);
  EXPECT_EQ(sources.count(0), 1u);
  std::set<std::pair<double, double>> uvAt1;
  for (size_t v = 0; v < m.positions.size(); ++v)
    if (m.sourceCoord[v] == 1) uvAt1.insert({m.uvs[v].x, m.uvs[v].y});
  EXPECT_EQ(uvAt1, (std::set<std::pair<double, double>>{{1, 0}, {0, 0}}));
  // one uv per coordinate (no texCoordIndex): no seam, no split
  in.texCoords = {{0, 0}, {0.5, 0}, {1, 0}, {0, 1}, {0.5, 1}, {1, 1}};
  in.texCoordIndex.clear();
  m = indexedFaceSet(in, kPlace, d);
  EXPECT_EQ(m.positions.size(), 6u);
  for (size_t v = 0; v < 6; ++v) EXPECT_EQ(m.uvs[v], in.texCoords[m.sourceCoord[v]]);
}

TEST(IndexedFaceSet, DefaultTextureMappingFromTheBoundingBox) {
  // Box 4 (X) x 2 (Y) x 1 (Z): s along X over 0..1, t along Y over 0..2/4.
  PolygonInput in;
  in.coords = {{-2, -1, 0}, {2, -1, 0}, {2, 1, 1}, {-2, 1, 1}};
  in.coordIndex = {0, 1, 2, 3};
  in.generateTexCoords = true;
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (size_t v = 0; v < m.positions.size(); ++v) {
    EXPECT_DOUBLE_EQ(m.uvs[v].x, (m.positions[v].x + 2) / 4);
    EXPECT_DOUBLE_EQ(m.uvs[v].y, (m.positions[v].y + 1) / 4);
  }
}

TEST(IndexedFaceSet, BadIndicesAreWarnedAtTheNodeAndTheOtherFacesSurvive) {
  PolygonInput in = unitSquare();
  in.coordIndex = {0, 1,  2,  -1,  // face 0: fine
                   0, 1,  9,  -1,  // face 1: 9 is out of range (4 coordinates)
                   0, -5, 2,  -1,  // face 2: negative
                   0, 1,  -1,      // face 3: 2 vertices
                   0, 1,  1,  -1,  // face 4: only 2 distinct coordinates
                   0, 2,  3};      // face 5: fine, no final -1
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  expectWellFormed(m);
  EXPECT_EQ(m.indices.size(), 6u);        // faces 0 and 5
  EXPECT_NEAR(totalArea(m), 1.0, 1e-15);  // together the unit square
  EXPECT_EQ(countRule(d, "x3d.geometry.index"), 2u);
  EXPECT_EQ(countRule(d, "x3d.geometry.face"), 1u);
  EXPECT_EQ(countRule(d, "x3d.geometry.degenerate"), 1u);
  ASSERT_EQ(d.items.size(), 4u);
  for (const auto& x : d.items) {
    EXPECT_EQ(x.severity, Severity::Warning);
    EXPECT_EQ(x.file, "body.x3d");
    EXPECT_EQ(x.line, 42);
    EXPECT_EQ(x.column, 7);
  }
  EXPECT_EQ(d.items[0].format(),
            "body.x3d:42:7: warning: IndexedFaceSet: coordIndex[6] = 9 is out of range (4 coordinates); face 1 "
            "skipped [x3d.geometry.index]");
  EXPECT_NE(d.items[1].message.find("coordIndex[9] = -5 is negative"), std::string::npos);
  EXPECT_NE(d.items[2].message.find("face 3"), std::string::npos);
}

TEST(IndexedFaceSet, CollinearFaceIsSkipped) {
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {0, 1, 0}};
  in.coordIndex = {0, 1, 2, 3, -1, 0, 1, 4, -1};
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_EQ(m.indices.size(), 3u);
  EXPECT_EQ(countRule(d, "x3d.geometry.degenerate"), 1u);
}

TEST(IndexedFaceSet, AttributeIndexListsOfTheWrongLengthAreDropped) {
  PolygonInput in = unitSquare();
  in.texCoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  in.texCoordIndex = {0, 1, 2};  // 3 entries for 4 corners
  in.colors = {{1, 0, 0, 1}};
  in.colorPerVertex = false;
  in.colorIndex = {0, 0};  // fine: at least one per face
  in.normals = {{0, 0, 1}};
  in.normalIndex = {0, 0, -1, 0, 0};  // a -1 where coordIndex has none
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_EQ(m.indices.size(), 6u);  // the geometry survives
  EXPECT_TRUE(m.uvs.empty());
  EXPECT_EQ(m.colours.size(), m.positions.size());
  EXPECT_EQ(countRule(d, "x3d.geometry.count"), 2u) << d.format();
  for (const auto& n : m.normals) expectNear(n, {0, 0, 1});  // generated instead
  // fewer colours than faces (per face, no colorIndex) and fewer texCoords than coordinates
  in.colorIndex.clear();
  in.colors = {};
  in.texCoordIndex.clear();
  in.texCoords = {{0, 0}, {1, 0}};
  Diagnostics d2;
  const TriangleMesh m2 = indexedFaceSet(in, kPlace, d2);
  EXPECT_TRUE(m2.uvs.empty());
  EXPECT_EQ(m2.indices.size(), 6u);
}

TEST(IndexedFaceSet, BadAttributeIndexKeepsTheFaceWithAFallback) {
  // A texCoordIndex pointing past the texture coordinates (as KoreanCharacter09Ru's does): the
  // face stays — a hole in a skin is worse than one wrong uv — and that corner gets (0, 0).
  PolygonInput in;
  in.coords = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  in.coordIndex = {0, 1, 2, -1, 0, 2, 3, -1};
  in.texCoords = {{0, 0}, {1, 0}, {1, 1}};
  in.texCoordIndex = {0, 1, 2, -1, 0, 2, 7, -1};  // 7: out of range
  in.normals = {{0, 0, 1}};
  in.normalPerVertex = false;
  in.normalIndex = {0, -3};  // face 1: negative -> its face normal, (0,0,1) too
  in.colors = {{1, 0, 0, 1}};
  in.colorIndex = {0, 0, 0, -1, 0, 0, 5, -1};
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  ASSERT_EQ(m.indices.size(), 6u);
  EXPECT_NEAR(totalArea(m), 1.0, 1e-15);
  ASSERT_EQ(countRule(d, "x3d.geometry.index"), 3u) << d.format();
  EXPECT_NE(
      d.format().find("texCoordIndex[6] = 7 is out of range (3 values); face 1 uses texture coordinate (0, 0) there"),
      std::string::npos)
      << d.format();
  EXPECT_NE(d.format().find("normalIndex[1] = -3 is negative; face 1 uses the face normal there"), std::string::npos);
  EXPECT_NE(d.format().find("colorIndex[6] = 5 is out of range (1 values); face 1 uses opaque white there"),
            std::string::npos);
  // the corner at coordinate 3 (only in face 1) has the fallbacks
  for (size_t v = 0; v < m.positions.size(); ++v) {
    if (m.sourceCoord[v] != 3) continue;
    EXPECT_EQ(m.uvs[v], glm::dvec2(0, 0));
    EXPECT_EQ(m.colours[v], glm::dvec4(1, 1, 1, 1));
    EXPECT_EQ(m.normals[v], glm::dvec3(0, 0, 1));
  }
}

TEST(IndexedFaceSet, ZeroLengthGivenNormalFallsBackToTheFaceNormal) {
  PolygonInput in = unitSquare();
  in.normals = {{0, 0, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_EQ(countRule(d, "x3d.geometry.normal"), 1u);
  for (const auto& n : m.normals) expectNear(n, {0, 0, 1});
}

TEST(IndexedFaceSet, ThousandsOfBadFacesGiveTenWarningsAndOneNote) {
  PolygonInput in = unitSquare();
  in.coordIndex.clear();
  for (int f = 0; f < 1000; ++f) in.coordIndex.insert(in.coordIndex.end(), {0, 1, 99, -1});
  Diagnostics d;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_TRUE(m.indices.empty());
  EXPECT_EQ(d.count(Severity::Warning), 10u);
  ASSERT_EQ(d.count(Severity::Note), 1u);
  EXPECT_NE(d.items.back().message.find("990 more"), std::string::npos);
}

TEST(IndexedFaceSet, HugeSelfIntersectingFaceIsFannedWithAWarning) {
  // 10,000 random points as one face: no simple polygon, so ear clipping cannot finish within its
  // budget; the face still becomes n - 2 triangles and the user is told.
  PolygonInput in;
  uint32_t seed = 12345;
  auto next = [&] {  // a small LCG: the test does not depend on <random>'s distributions
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / double(1 << 24) * 2 - 1;
  };
  for (int i = 0; i < 10000; ++i) {
    in.coords.push_back({next(), next(), 0});
    in.coordIndex.push_back(i);
  }
  Diagnostics d;
  const double t0 = threadSeconds();
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_LT(threadSeconds() - t0, 2.0);
  EXPECT_EQ(countRule(d, "x3d.geometry.triangulation"), 1u) << d.format();
  EXPECT_LE(m.indices.size(), 3u * 9998);
  EXPECT_GT(m.indices.size(), 3u * 9000);
}

TEST(IndexedFaceSet, EmptyInputGivesAnEmptyMesh) {
  Diagnostics d;
  PolygonInput in;
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  EXPECT_TRUE(m.positions.empty());
  EXPECT_TRUE(m.indices.empty());
  EXPECT_TRUE(d.items.empty());
}

TEST(IndexedFaceSet, HundredThousandVertexGridIsFast) {
  // 317 x 317 = 100,489 coordinates on a wavy surface, 316^2 = 99,856 quads, smoothed normals.
  const int n = 317;
  PolygonInput in;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) in.coords.push_back({i * 0.01, j * 0.01, 0.05 * std::sin(i * 0.1) * std::cos(j * 0.1)});
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
      in.coordIndex.insert(in.coordIndex.end(), {j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i, -1});
  in.creaseAngle = 0.5;
  Diagnostics d;
  const double t0 = threadSeconds();
  const TriangleMesh m = indexedFaceSet(in, kPlace, d);
  const double seconds = threadSeconds() - t0;  // CPU time
  RecordProperty("seconds", std::to_string(seconds));
  EXPECT_LT(seconds, 2.0);  // about 0.1 s in Release on the project machine
  EXPECT_EQ(m.indices.size(), 6u * 316 * 316);
  EXPECT_EQ(m.positions.size(), static_cast<size_t>(n * n));  // a smooth surface: no split at all
  EXPECT_TRUE(d.items.empty());
}
