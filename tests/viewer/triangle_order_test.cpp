// viewer/triangle_order.h: the vertex-cache order is a permutation of the triangles and draws a
// mesh with far fewer cache misses than a poor order.
#include "viewer/triangle_order.h"

#include "core/ogre_xml.h"
#include "tests/support/test_util.h"
#include "viewer/mannequin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace hanim::viewer::test {
namespace {

// An n × n grid of quads, two triangles each, in the given triangle order.
std::vector<uint32_t> grid(uint32_t n) {
  std::vector<uint32_t> idx;
  for (uint32_t y = 0; y < n; ++y)
    for (uint32_t x = 0; x < n; ++x) {
      const uint32_t a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
      idx.insert(idx.end(), {a, b, d, a, d, c});
    }
  return idx;
}

std::vector<uint32_t> reorder(const std::vector<uint32_t>& idx, const std::vector<uint32_t>& order) {
  std::vector<uint32_t> out;
  for (uint32_t t : order) out.insert(out.end(), idx.begin() + 3 * t, idx.begin() + 3 * t + 3);
  return out;
}

std::vector<uint32_t> shuffled(const std::vector<uint32_t>& idx) {
  std::vector<uint32_t> order(idx.size() / 3);
  std::iota(order.begin(), order.end(), 0u);
  std::mt19937 rng(7);
  std::shuffle(order.begin(), order.end(), rng);
  return reorder(idx, order);
}

void expectPermutation(std::vector<uint32_t> order, size_t triangles) {
  ASSERT_EQ(order.size(), triangles);
  std::sort(order.begin(), order.end());
  for (size_t t = 0; t < triangles; ++t) ASSERT_EQ(order[t], t);
}

// The ACMR of a FIFO cache, worked by hand: one triangle misses 3; a second sharing an edge
// misses 1 more; a triangle whose vertices fell out of a 3-entry cache misses all 3 again.
TEST(TriangleOrder, CacheMissRatioByHand) {
  EXPECT_DOUBLE_EQ(averageCacheMissRatio({0, 1, 2}, 32), 3.0);
  EXPECT_DOUBLE_EQ(averageCacheMissRatio({0, 1, 2, 0, 2, 3}, 32), 2.0);          // 4 misses / 2
  EXPECT_DOUBLE_EQ(averageCacheMissRatio({0, 1, 2, 3, 4, 5, 0, 1, 2}, 3), 3.0);  // 9 / 3
  EXPECT_DOUBLE_EQ(averageCacheMissRatio({}, 32), 0.0);
}

// A 100 × 100 grid drawn in random order misses about 3 vertices per triangle; in the computed
// order well under 1 (the row order it was built in gives ~1: its rows are longer than the cache).
TEST(TriangleOrder, GridInRandomOrderBecomesCacheFriendly) {
  const std::vector<uint32_t> rows = grid(100), mixed = shuffled(rows);
  const size_t vertices = 101 * 101, triangles = rows.size() / 3;
  const std::vector<uint32_t> order = vertexCacheOrder(mixed, vertices);
  expectPermutation(order, triangles);
  const double before = averageCacheMissRatio(mixed, 32), rowOrder = averageCacheMissRatio(rows, 32);
  const double after = averageCacheMissRatio(reorder(mixed, order), 32);
  EXPECT_GT(before, 2.5);
  EXPECT_GT(rowOrder, 0.95);
  EXPECT_LT(after, 0.75) << "before " << before << ", row order " << rowOrder;
  // deterministic
  EXPECT_EQ(vertexCacheOrder(mixed, vertices), order);
}

// Separate triangles (a soup: nothing to share) stay in their order, each taken once, in linear
// time; an index beyond the vertex count leaves the order as given.
TEST(TriangleOrder, SoupsAndBadIndices) {
  std::vector<uint32_t> soup;
  for (uint32_t t = 0; t < 50000; ++t) soup.insert(soup.end(), {3 * t, 3 * t + 1, 3 * t + 2});
  const std::vector<uint32_t> order = vertexCacheOrder(soup, soup.size());
  expectPermutation(order, 50000);
  EXPECT_TRUE(std::is_sorted(order.begin(), order.end()));
  const std::vector<uint32_t> bad = vertexCacheOrder({0, 1, 2, 2, 1, 9}, 4);
  EXPECT_EQ(bad, (std::vector<uint32_t>{0, 1}));
  EXPECT_TRUE(vertexCacheOrder({}, 0).empty());
}

// The better of the two orders is drawn: a shuffled grid is reordered; the built-in mannequin,
// built ring by ring around each capsule (FIFO misses ~0.52 per triangle), keeps its own order,
// which Forsyth's walk would make worse (~0.69).
TEST(TriangleOrder, TheBetterOrderIsDrawn) {
  const std::vector<uint32_t> mixed = shuffled(grid(100));
  const std::vector<uint32_t> drawn = cacheFriendlyIndices(mixed, 101 * 101);
  EXPECT_LT(averageCacheMissRatio(drawn, 32), 0.75);
  EXPECT_EQ(cacheFriendlyIndices(drawn, 101 * 101), drawn);  // nothing left to gain
  const Mannequin m = makeMannequin(MannequinDetail{}, {0.25f, 0.35f, 0.75f}, {0.85f, 0.65f, 0.5f});
  size_t kept = 0;
  for (const SubMesh& sm : m.mesh.submeshes) {
    const size_t vertices = m.mesh.geometryOf(sm).vertexCount();
    const std::vector<uint32_t> forsyth = reorder(sm.indices, vertexCacheOrder(sm.indices, vertices));
    if (averageCacheMissRatio(forsyth, 32) >= 0.95 * averageCacheMissRatio(sm.indices, 32)) {
      EXPECT_EQ(cacheFriendlyIndices(sm.indices, vertices), sm.indices);
      ++kept;
    }
  }
  EXPECT_GT(kept, 0u) << "the mannequin's order no longer beats Forsyth's: this test checks nothing";
}

// The sample humanoid's skin as converted: fewer misses than the converter's order.
TEST(TriangleOrder, MirasSkin) {
  const std::string mira = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/Mira.x3d";
  const std::string x3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
  if (!hanim::test::fileExists(mira) || !hanim::test::fileExists(x3d2ogre))
    GTEST_SKIP() << "samples or x3d2ogre missing";
  hanim::test::TempDir dir;
  ASSERT_EQ(hanim::test::run({x3d2ogre, mira, "-o", dir.path()}).exitCode, 0);
  const Mesh mesh = readMeshXmlFile(dir.file("Mira.mesh.xml"));
  ASSERT_EQ(mesh.submeshes.size(), 1u);
  const SubMesh& sm = mesh.submeshes[0];
  const std::vector<uint32_t> order = vertexCacheOrder(sm.indices, mesh.geometryOf(sm).vertexCount());
  expectPermutation(order, sm.indices.size() / 3);
  const double before = averageCacheMissRatio(sm.indices, 32);
  const double after = averageCacheMissRatio(reorder(sm.indices, order), 32);
  std::printf("Mira: ACMR (FIFO 32) %.3f as converted, %.3f in vertex-cache order\n", before, after);
  EXPECT_LT(after, 0.8 * before);
}

}  // namespace
}  // namespace hanim::viewer::test
