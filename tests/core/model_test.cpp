// Skeleton forward kinematics, clip sampling, weight limiting and skinning, on numbers worked by hand.
#include "core/clip.h"
#include "core/mesh.h"
#include "core/quaternion.h"
#include "core/skeleton.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hanim;

namespace {
constexpr float kPi = 3.14159265358979f;
Bone bone(const char* n, int parent, glm::vec3 p, glm::quat r = glm::quat(1, 0, 0, 0)) {
  Bone b;
  b.name = n;
  b.parent = parent;
  b.bind.translation = p;
  b.bind.rotation = r;
  return b;
}
void expectNear(glm::vec3 a, glm::vec3 b, float tol = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}
}  // namespace

TEST(Skeleton, ForwardKinematicsOfAChain) {
  // root at (0,1,0) turned 90° about Z; child 1 m along the root's +X -> model (0,2,0);
  // grandchild 0.5 m along its +X, child also turned 90° about Z -> model (-0.5,2,0)
  Skeleton s;
  s.bones = {bone("root", -1, {0, 1, 0}, quatFromAxisAngle(glm::vec3(0, 0, 1), kPi / 2)),
             bone("a", 0, {1, 0, 0}, quatFromAxisAngle(glm::vec3(0, 0, 1), kPi / 2)), bone("b", 1, {0.5f, 0, 0})};
  ASSERT_EQ(s.validate(), "");
  const auto m = s.bindModel();
  expectNear(m[1].translation, {0, 2, 0});
  expectNear(m[2].translation, {-0.5f, 2, 0});
  EXPECT_NEAR(angleBetween(m[2].rotation, quatFromAxisAngle(glm::vec3(0, 0, 1), kPi)), 0.0f, 1e-6f);
}

TEST(Skeleton, ScaleIsInheritedComponentWise) {
  // parent scale 2 (uniform): the child's 1 m offset becomes 2 m, its own scale 3 gives 6
  Skeleton s;
  s.bones = {bone("root", -1, {0, 0, 0}), bone("a", 0, {1, 0, 0})};
  s.bones[0].bind.scale = glm::vec3(2);
  s.bones[1].bind.scale = glm::vec3(3);
  const auto m = s.bindModel();
  expectNear(m[1].translation, {2, 0, 0});
  expectNear(m[1].scale, {6, 6, 6});
}

TEST(Skeleton, ParentsMayFollowChildren) {
  Skeleton s;
  s.bones = {bone("child", 1, {1, 0, 0}), bone("root", -1, {0, 5, 0})};
  ASSERT_EQ(s.validate(), "");
  EXPECT_EQ(s.order(), (std::vector<int>{1, 0}));
  expectNear(s.bindModel()[0].translation, {1, 5, 0});
}

TEST(Skeleton, ValidateNamesTheProblem) {
  Skeleton s;
  s.bones = {bone("a", 1, {}), bone("b", 0, {})};
  EXPECT_NE(s.validate().find("own ancestor"), std::string::npos);
  s.bones = {bone("a", -1, {}), bone("a", 0, {})};
  EXPECT_NE(s.validate().find("two bones"), std::string::npos);
  s.bones = {bone("a", 7, {})};
  EXPECT_NE(s.validate().find("out of range"), std::string::npos);
}

TEST(Clip, SamplingHoldsEndsAndInterpolates) {
  Track t;
  t.bone = "a";
  Key k0, k1;
  k0.time = 1.0f;
  k0.pose.translation = {0, 0, 0};
  k1.time = 3.0f;
  k1.pose.translation = {2, 4, 0};
  k1.pose.rotation = quatFromAxisAngle(glm::vec3(0, 1, 0), kPi / 2);
  t.keys = {k0, k1};
  expectNear(sampleTrack(t, 0.0f).translation, {0, 0, 0});     // hold before the first key
  expectNear(sampleTrack(t, 5.0f).translation, {2, 4, 0});     // hold after the last
  expectNear(sampleTrack(t, 2.5f).translation, {1.5f, 3, 0});  // 3/4 of the way
  // halfway in rotation: 45° by either interpolation
  EXPECT_NEAR(angleBetween(sampleTrack(t, 2.0f).rotation, glm::quat(1, 0, 0, 0)) * 180 / kPi, 45.0f, 1e-4f);
  EXPECT_NEAR(angleBetween(sampleTrack(t, 2.0f, true).rotation, glm::quat(1, 0, 0, 0)) * 180 / kPi, 45.0f, 1e-4f);
}

TEST(Clip, EqualKeyTimesMakeAStep) {
  Track t;
  t.bone = "a";
  Key a, b, c;
  a.time = 0;
  b.time = 1;
  b.pose.translation = {1, 0, 0};
  c.time = 1;
  c.pose.translation = {5, 0, 0};
  t.keys = {a, b, c};
  expectNear(sampleTrack(t, 0.5f).translation, {0.5f, 0, 0});
  expectNear(sampleTrack(t, 1.0f).translation, {5, 0, 0});
}

TEST(Weights, LimitKeepsFourStrongestAndRenormalises) {
  std::vector<BoneAssignment> a = {{0, 1, 0.1f},  {0, 2, 0.3f}, {0, 3, 0.2f},  {0, 4, 0.2f}, {0, 5, 0.15f},
                                   {0, 6, 0.05f}, {1, 0, 0.5f}, {1, 0, 0.25f},  // duplicate pair: merged to 0.75
                                   {2, 1, 0.0f}};  // zero weight: dropped, vertex 2 unweighted
  const WeightReport r = limitWeights(a, 3);
  EXPECT_EQ(r.verticesOverLimit, 1u);
  EXPECT_EQ(r.influencesDropped, 2u);
  EXPECT_FLOAT_EQ(r.maxDroppedWeight, 0.1f);
  EXPECT_EQ(r.verticesUnweighted, 1u);
  ASSERT_EQ(a.size(), 5u);
  // vertex 0 keeps 0.3, 0.2 (bone 3 before 4 on the tie), 0.2, 0.15: sum 0.85
  EXPECT_EQ(a[0].bone, 2);
  EXPECT_NEAR(a[0].weight, 0.3f / 0.85f, 1e-7f);
  EXPECT_EQ(a[1].bone, 3);
  EXPECT_EQ(a[2].bone, 4);
  EXPECT_EQ(a[3].bone, 5);
  // vertex 1: one influence 0.75 -> 1
  EXPECT_EQ(a[4].vertex, 1u);
  EXPECT_FLOAT_EQ(a[4].weight, 1.0f);
}

TEST(Skinning, TwoBonesHalfAndHalf) {
  // bone 0 at the origin, bone 1 at (0,1,0) turned 90° about Z in the pose.
  // Vertex (0,2,0), weights 0.5/0.5: bone 0 leaves it, bone 1 maps it to (-1,1,0); mean (-0.5,1.5,0).
  Skeleton s;
  s.bones = {bone("j0", -1, {0, 0, 0}), bone("j1", 0, {0, 1, 0})};
  std::vector<Transform> local = s.bindLocal();
  local[1].rotation = quatFromAxisAngle(glm::vec3(0, 0, 1), kPi / 2);
  Geometry g;
  g.positions = {{0, 2, 0}, {0, 2, 0}, {1, 0, 0}};
  g.normals = {{1, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  std::vector<BoneAssignment> w = {{0, 0, 0.5f}, {0, 1, 0.5f}, {1, 1, 2.0f}};  // vertex 1: sum 2 -> divided
  const SkinnedVertices out = skin(g, w, s.bindModel(), s.toModel(local));
  expectNear(out.positions[0], {-0.5f, 1.5f, 0});
  expectNear(out.positions[1], {-1, 1, 0});
  expectNear(out.normals[1], {0, 1, 0});
  // vertex 2 has no weight: follows the lowest bone used (j0, unmoved)
  expectNear(out.positions[2], {1, 0, 0});
  // normal of vertex 0: (1,0,0) and (0,1,0) averaged, renormalised
  expectNear(out.normals[0], {std::sqrt(0.5f), std::sqrt(0.5f), 0});
}
