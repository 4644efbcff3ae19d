// Every IndexedFaceSet of the real-world corpus (../shared/corpus/x3d, read with the scene loader)
// converts: the mesh is well formed, each output vertex sits on its source coordinate, and the
// triangle count and total area equal what an independent pass over coordIndex predicts (faces
// with bad indices or zero area out, n - 2 triangles per polygon).
#include "converters/x3d/scene.h"
#include "converters/x3d2ogre/geometry.h"
#include "tests/converters/x3d2ogre/geometry_test_support.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::x3d;
using namespace geomtest;

namespace {

PolygonInput readFaceSet(const Node& n) {
  PolygonInput in;
  if (const Field* f = n.field("coordIndex")) in.coordIndex = parseMFInt32(*f);
  if (const Field* f = n.field("texCoordIndex")) in.texCoordIndex = parseMFInt32(*f);
  if (const Field* f = n.field("normalIndex")) in.normalIndex = parseMFInt32(*f);
  if (const Field* f = n.field("creaseAngle")) in.creaseAngle = parseSFFloat(*f);
  if (const Field* f = n.field("ccw")) in.ccw = parseSFBool(*f);
  if (const Field* f = n.field("normalPerVertex")) in.normalPerVertex = parseSFBool(*f);
  for (const Node* c : n.childrenIn("coord"))
    if (const Field* f = c->field("point")) in.coords = parseMFVec3f(*f);
  for (const Node* c : n.childrenIn("texCoord"))
    if (const Field* f = c->field("point")) in.texCoords = parseMFVec2f(*f);
  for (const Node* c : n.childrenIn("normal"))
    if (const Field* f = c->field("vector")) in.normals = parseMFVec3f(*f);
  return in;
}

// The independent prediction: per face, valid indices, at least 3 distinct positions and a
// non-zero Newell area; then n - 2 triangles covering that area.
struct Expected {
  size_t triangles = 0;
  double area = 0;
};
Expected predict(const PolygonInput& in) {
  Expected e;
  std::vector<int32_t> face;
  auto close = [&] {
    bool ok = face.size() >= 3;
    for (int32_t i : face) ok = ok && i >= 0 && static_cast<size_t>(i) < in.coords.size();
    if (ok) {
      glm::dvec3 newell(0.0);
      for (size_t k = 0; k < face.size(); ++k)
        newell += glm::cross(in.coords[face[k]], in.coords[face[(k + 1) % face.size()]]);
      const double area = glm::length(newell) / 2;
      if (area > 1e-12) {
        e.triangles += face.size() - 2;
        e.area += area;
      }
    }
    face.clear();
  };
  for (int32_t i : in.coordIndex) {
    if (i == -1)
      close();
    else
      face.push_back(i);
  }
  close();
  return e;
}

class CorpusFaceSets : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(CorpusFaceSets, ConvertAsPredicted) {
  const std::string path = test::corpusFile(std::string("x3d/") + GetParam() + ".x3d");
  if (path.empty()) GTEST_SKIP() << "../shared/corpus is not here";
  const std::unique_ptr<Scene> scene = Scene::load(path);
  size_t faceSets = 0;
  for (const Node* n : scene->allNodes()) {
    if (n->use || n->type != "IndexedFaceSet") continue;
    ++faceSets;
    const PolygonInput in = readFaceSet(*n);
    Diagnostics d;
    const TriangleMesh m = indexedFaceSet(in, {path, n->place.line, n->place.column}, d);
    SCOPED_TRACE("IndexedFaceSet at line " + std::to_string(n->place.line));
    expectWellFormed(m);
    for (size_t v = 0; v < m.positions.size(); ++v) {
      ASSERT_GE(m.sourceCoord[v], 0);
      ASSERT_LT(static_cast<size_t>(m.sourceCoord[v]), in.coords.size());
      EXPECT_EQ(m.positions[v], in.coords[m.sourceCoord[v]]);
    }
    const Expected e = predict(in);
    EXPECT_EQ(m.indices.size() / 3, e.triangles);
    EXPECT_NEAR(totalArea(m), e.area, 1e-9 * std::max(1.0, e.area));
    for (const Diagnostic& x : d.items) {
      EXPECT_NE(x.severity, Severity::Error);
      EXPECT_EQ(x.line, n->place.line);
    }
  }
  EXPECT_GT(faceSets, 0u);
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusFaceSets,
                         ::testing::Values("BoxMan", "DiamondManLOA1", "HAnim1SpecificationLOA3Animation", "JinLOA4",
                                           "JoeHAnimKick1a", "JoeKick", "KoreanCharacter09Ru",
                                           "KoreanCharacterMotionAnnexD01Jin"));

TEST(CorpusFaceSets, KnownDefectsAreReportedWithTheirPlace) {
  // KoreanCharacter09Ru: the first IndexedFaceSet (line 45) has texCoordIndex[188] = 42 with 42
  // texture coordinates (checked with a text editor); JinLOA4 line 213 face 46 repeats one point
  // under indices 14 and 16.
  struct Case {
    const char* file;
    int line;
    const char* text;
  };
  for (const Case c : {Case{"KoreanCharacter09Ru", 45, "texCoordIndex[188] = 42 is out of range (42 values)"},
                       Case{"JinLOA4", 213, "face 46 (coordIndex position 184) has zero area"}}) {
    const std::string path = test::corpusFile(std::string("x3d/") + c.file + ".x3d");
    if (path.empty()) GTEST_SKIP() << "../shared/corpus is not here";
    const std::unique_ptr<Scene> scene = Scene::load(path);
    bool found = false;
    for (const Node* n : scene->allNodes()) {
      if (n->use || n->type != "IndexedFaceSet" || n->place.line != c.line) continue;
      Diagnostics d;
      indexedFaceSet(readFaceSet(*n), {path, n->place.line, n->place.column}, d);
      found = d.format().find(c.text) != std::string::npos;
      EXPECT_TRUE(found) << d.format();
    }
    EXPECT_TRUE(found) << c.file;
  }
}
