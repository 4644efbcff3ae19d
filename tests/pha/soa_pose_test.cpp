// SoA poses: the slot layout (every parent in an earlier group), local-to-model four bones at a
// time against the scalar compose() (and core's Skeleton::toModel), the SoA blends against
// blendInto(), and the skinning matrices against matrix products of core's toMatrix().
#include "pha/pose.h"
#include "pha/simd.h"
#include "pha/skinning_matrices.h"
#include "pha/soa_blend.h"

#include "core/hanim_tables.h"
#include "tests/pha/blend_support/blend_fixtures.h"
#include "tests/pha/blend_support/random_clips.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::blendtest;

namespace {

#ifdef HANIM_PHA_SSE2
constexpr float kSameResult = 0.0f;
#else
constexpr float kSameResult = 1e-6f;
#endif

Pose randomPose(std::mt19937& rng, const Skeleton& s) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Pose p = s.bindLocal();
  for (Transform& t : p) {
    t.rotation = randomRotation(rng);
    t.translation += glm::vec3(u(rng), u(rng), u(rng)) * 0.1f;
    if (rng() % 4 == 0) t.scale = glm::vec3(1.0f + 0.5f * u(rng), 1.0f + 0.5f * u(rng), 1.0f + 0.5f * u(rng));
  }
  return p;
}

int depth(const Skeleton& s, int b) {
  int d = 1;
  for (int p = s.bones[size_t(b)].parent; p >= 0; p = s.bones[size_t(p)].parent) ++d;
  return d;
}

Skeleton loaSkeleton(int loa) {
  Skeleton s;
  const auto joints = jointsAtLoa(loa);
  for (const JointInfo* j : joints) {
    Bone b;
    b.name = j->name;
    s.bones.push_back(b);
  }
  for (size_t i = 0; i < joints.size(); ++i)
    s.bones[i].parent = s.find(expectedParent(joints[i]->name, loa).value_or(""));
  return s;
}

TEST(SoaLayout, EveryParentLiesInAnEarlierGroup) {
  std::mt19937 rng(3);
  for (int round = 0; round < 50; ++round) {
    const Skeleton s = randomSkeleton(rng, 1 + rng() % 80);
    const SkeletonLayout layout(s);
    std::vector<int> seen(layout.groupCount() * 4, 0);
    int deepest = 0;
    for (size_t b = 0; b < s.bones.size(); ++b) {
      const int slot = layout.slotOf(int(b));
      ASSERT_GE(slot, 0);
      ASSERT_EQ(layout.boneAt(size_t(slot)), int(b));
      ++seen[size_t(slot)];
      const int p = s.bones[b].parent;
      if (p >= 0) {
        EXPECT_LT(layout.slotOf(p) / 4, slot / 4) << "bone " << b;
      }
      deepest = std::max(deepest, depth(s, int(b)));
    }
    for (size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], layout.boneAt(k) >= 0 ? 1 : 0);
    EXPECT_GE(layout.groupCount(), std::max<size_t>((s.bones.size() + 3) / 4, size_t(deepest)));
  }
}

// The figures docs/blending.md gives for the H-Anim levels of articulation.
TEST(SoaLayout, HAnimLevelsOfArticulation) {
  const Skeleton loa2 = loaSkeleton(2), loa4 = loaSkeleton(4);
  ASSERT_EQ(loa2.validate(), "");
  ASSERT_EQ(loa2.bones.size(), 71u);
  ASSERT_EQ(loa4.bones.size(), 146u);
  EXPECT_EQ(SkeletonLayout(loa2).groupCount(), 22u);  // 71 joints, 16 on the longest chain
  EXPECT_EQ(SkeletonLayout(loa4).groupCount(), 39u);  // 146 joints, 28 on the longest chain
}

TEST(SoaLayout, LocalToModelEqualsComposeOneBoneAtATime) {
  std::mt19937 rng(11);
  for (int round = 0; round < 50; ++round) {
    const Skeleton s = randomSkeleton(rng, 1 + rng() % 60);
    const SkeletonLayout layout(s);
    const Pose local = randomPose(rng, s);
    Pose scalar(s.bones.size()), fast(s.bones.size());
    layout.localToModel(local.data(), scalar.data());
    SoaPose soaLocal, soaModel;
    layout.toSoa(local.data(), soaLocal);
    soaModel.resize(soaLocal.size());
    layout.localToModel(soaLocal, soaModel);
    layout.fromSoa(soaModel, fast.data());
    const Pose core = s.toModel(local);  // core's forward kinematics, a third path
    for (size_t b = 0; b < s.bones.size(); ++b) {
      EXPECT_LE(maxDifference(fast[b], scalar[b]), kSameResult) << b;
      EXPECT_LE(maxDifference(fast[b], core[b]), kSameResult) << b;
    }
    // toSoa / fromSoa keep every transform
    Pose back(s.bones.size());
    layout.fromSoa(soaLocal, back.data());
    for (size_t b = 0; b < s.bones.size(); ++b) EXPECT_EQ(back[b], local[b]);
  }
}

TEST(SoaBlend, EqualsBlendIntoOnTheMaskedLanes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> w(0.0f, 1.0f);
  for (int round = 0; round < 200; ++round) {
    Transform a[4], b[4], from[4], to[4];
    SoaTransform sa, sb, sf, st;
    for (int l = 0; l < 4; ++l) {
      for (Transform* t : {&a[l], &b[l], &from[l], &to[l]}) {
        t->rotation = randomRotation(rng);
        t->translation = glm::vec3(w(rng), w(rng), w(rng));
        t->scale = glm::vec3(0.5f + w(rng), 0.5f + w(rng), 0.5f + w(rng));
      }
      if (l == 1) b[l].rotation = -a[l].rotation;  // the same orientation on the other hemisphere
      if (l == 2) b[l] = a[l];
      sa.set(l, a[l]);
      sb.set(l, b[l]);
      sf.set(l, from[l]);
      st.set(l, to[l]);
    }
    const int lanes = int(rng() % 16);
    const RotationInterpolation r = round % 2 ? RotationInterpolation::Slerp : RotationInterpolation::Nlerp;
    const float weight = w(rng), param = w(rng);
    SoaTransform x = sa;
    blendGroup(x, sb, weight, lanes, r);
    SoaTransform y = sa;
    blendTransitionGroup(y, sf, st, param, weight, lanes, r);
    // the staged form over a pose of one group gives the same
    SoaPose z{sa};
    const uint32_t group = 0;
    BlendScratch scratch;
    blendTransition(z, &group, &lanes, &sf, &st, 1, param, weight, r, scratch);
    for (int l = 0; l < 4; ++l) {
      Transform ex = a[l], ey = a[l];
      if (lanes >> l & 1) {
        blendInto(ex, b[l], weight, r);
        Transform seg = from[l];
        blendInto(seg, to[l], param, r);
        blendInto(ey, seg, weight, r);
      }
      EXPECT_LE(maxDifference(x.get(l), ex), kSameResult) << round << " lane " << l;
      EXPECT_LE(maxDifference(y.get(l), ey), kSameResult) << round << " lane " << l;
      EXPECT_LE(maxDifference(z[0].get(l), ey), kSameResult) << round << " lane " << l;
    }
    SoaTransform c = sa;
    copyLanes(c, sb, lanes);
    for (int l = 0; l < 4; ++l) EXPECT_EQ(c.get(l), (lanes >> l & 1) ? b[l] : a[l]);
  }
}

// A skinning matrix times the bone's model-space bind matrix is its model-space pose matrix
// (T R S of core/transform.h toMatrix), for every bone of random skeletons and poses.
TEST(SkinningMatrices, CarryTheBindPoseToThePose) {
  std::mt19937 rng(17);
  for (int round = 0; round < 30; ++round) {
    Skeleton s = randomSkeleton(rng, 1 + rng() % 50);
    for (Bone& b : s.bones) b.bind.scale = glm::vec3(b.bind.scale.x);  // skinning needs no shear: uniform
    const SkeletonLayout layout(s);
    Pose local = randomPose(rng, s);
    for (Transform& t : local) t.scale = glm::vec3(t.scale.x);
    SoaPose soaLocal, soaModel;
    layout.toSoa(local.data(), soaLocal);
    soaModel.resize(soaLocal.size());
    layout.localToModel(soaLocal, soaModel);
    std::vector<glm::mat4> m(s.bones.size(), glm::mat4(0.0f));
    SkinningMatrices(layout, s).write(soaModel, m.data());
    const Pose bind = s.bindModel(), pose = s.toModel(local);
    for (size_t b = 0; b < s.bones.size(); ++b) {
      const glm::mat4 got = m[b] * toMatrix(bind[b]), want = toMatrix(pose[b]);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
          EXPECT_NEAR(got[c][r], want[c][r], 2e-5f) << "bone " << b << " [" << c << "][" << r << "]";
    }
  }
}

}  // namespace
