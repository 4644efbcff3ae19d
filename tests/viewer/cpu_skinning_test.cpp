// viewer/cpu_skinning: the frame loop's in-place skinning must equal core::skin (OGRE-exact LBS,
// ogre-xml.md §5.7), which is the independent reference here.
#include "viewer/cpu_skinning.h"

#include "core/clip.h"
#include "core/mesh.h"
#include "tests/support/test_model.h"
#include "viewer/mannequin.h"

#include <gtest/gtest.h>

namespace hanim::viewer {
namespace {

void expectSameAsCore(const Geometry& g, const std::vector<BoneAssignment>& a, const Skeleton& sk,
                      const std::vector<Transform>& local) {
  const std::vector<Transform> bind = sk.bindModel(), pose = sk.toModel(local);
  const SkinnedVertices ref = skin(g, a, bind, pose);
  SkinningRig rig(g, a, sk.bones.size());
  std::vector<glm::mat4> palette;
  skinningPalette(bind, pose, palette);
  std::vector<float> p(3 * g.vertexCount()), n(3 * g.vertexCount());
  rig.skin(palette, p.data(), n.data());
  for (size_t v = 0; v < g.vertexCount(); ++v) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(p[3 * v + size_t(c)], ref.positions[v][c], 2e-6f) << "vertex " << v;
      if (!ref.normals.empty()) {
        EXPECT_NEAR(n[3 * v + size_t(c)], ref.normals[v][c], 2e-6f) << "normal " << v;
      }
    }
  }
}

TEST(CpuSkinning, EqualsCoreSkinOnTheTestModelAtSeveralTimes) {
  // the test model has non-identity bind rotations, a vertex with 6 weights and a rigid submesh
  const Skeleton sk = hanim::test::testSkeleton();
  const Mesh mesh = hanim::test::testMesh();
  for (const Clip& c : hanim::test::testClips())
    for (float t : {0.0f, 0.3f, 0.77f, c.length}) {
      const std::vector<Transform> local = samplePose(c, sk, t);
      for (const SubMesh& s : mesh.submeshes) expectSameAsCore(mesh.geometryOf(s), s.assignments, sk, local);
    }
}

TEST(CpuSkinning, UnweightedVerticesFollowTheLowestBoneLikeCore) {
  const Skeleton sk = hanim::test::testSkeleton();
  Geometry g;
  g.positions = {{0.1f, 1.2f, 0.0f}, {0.3f, 1.4f, 0.1f}, {0.0f, 1.0f, 0.2f}};
  g.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  // vertex 1 has no assignment; the lowest bone used is 2 (vl5); vertex 2's weights sum to 0.5
  const std::vector<BoneAssignment> a = {{0, 3, 1.0f}, {2, 2, 0.25f}, {2, 4, 0.25f}};
  const std::vector<Transform> local = samplePose(hanim::test::testClips()[1], sk, 0.6f);
  expectSameAsCore(g, a, sk, local);
}

TEST(CpuSkinning, BindPoseLeavesTheMannequinInPlaceAndAStaticMeshStaysPut) {
  const Mannequin m = makeMannequin(MannequinDetail::small());
  const Geometry& g = m.mesh.submeshes[0].geometry;
  SkinningRig rig(g, m.mesh.submeshes[0].assignments, m.skeleton.bones.size());
  std::vector<glm::mat4> palette;
  skinningPalette(m.skeleton.bindModel(), m.skeleton.bindModel(), palette);
  std::vector<float> p(3 * g.vertexCount());
  rig.skin(palette, p.data(), nullptr);
  for (size_t v = 0; v < g.vertexCount(); ++v)
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(p[3 * v + size_t(c)], g.positions[v][c], 1e-6f);
  SkinningRig none(g, {}, m.skeleton.bones.size());
  EXPECT_TRUE(none.isStatic());
}

TEST(CpuSkinning, MannequinWalkEqualsCoreSkin) {
  const Mannequin m = makeMannequin(MannequinDetail::small());
  for (float t : {0.1f, 0.45f}) {
    const std::vector<Transform> local = samplePose(m.clips[0], m.skeleton, t);
    for (const SubMesh& s : m.mesh.submeshes) expectSameAsCore(s.geometry, s.assignments, m.skeleton, local);
  }
}

TEST(Mannequin, TrianglesAreCounterClockwiseSeenFromOutsideAndSolesOnTheGround) {
  // viewers.md §1: clockwise triangles render black under VTK's two-sided lighting
  const Mannequin m = makeMannequin();
  size_t vertices = 0, checked = 0;
  float minY = 1e9f;
  for (const SubMesh& s : m.mesh.submeshes) {
    const Geometry& g = s.geometry;
    vertices += g.vertexCount();
    for (const glm::vec3& p : g.positions) minY = std::min(minY, p.y);
    for (size_t i = 0; i + 2 < s.indices.size(); i += 3) {
      const glm::vec3 a = g.positions[s.indices[i]], b = g.positions[s.indices[i + 1]],
                      c = g.positions[s.indices[i + 2]];
      const glm::vec3 face = glm::cross(b - a, c - a);
      if (glm::length(face) < 1e-9f) continue;  // degenerate (zero-length knee caps)
      const glm::vec3 n = g.normals[s.indices[i]] + g.normals[s.indices[i + 1]] + g.normals[s.indices[i + 2]];
      EXPECT_GT(glm::dot(face, n), 0.0f) << "triangle " << i / 3 << " of " << s.material;
      ++checked;
    }
  }
  // 19 capsules * (24 * (2 * 8 + 26) + 2) = 19 * 1010 = 19,190 (the "~20k vertices" of the bench)
  EXPECT_EQ(vertices, 19190u);
  EXPECT_GT(checked, 30000u);
  EXPECT_NEAR(minY, 0.0f, 1e-6f);  // R3.2: soles at Y = 0 (foot capsule 0.045 - radius 0.045)
}

}  // namespace
}  // namespace hanim::viewer
