// R3.7 (pha-spec §3): clips rotate joints; only the root translates. Played on a model of other
// proportions, a pose keeps the model's bone offsets and scales, and the root's trajectory moves
// by the difference of the two root bind positions. Numbers by hand.
#include "pha/retarget.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

using namespace hanim;
using namespace hanim::pha;

namespace {

Skeleton twoBones(glm::vec3 root, glm::vec3 child, glm::vec3 childScale = glm::vec3(1.0f)) {
  Skeleton s;
  Bone r;
  r.name = "humanoid_root";
  r.bind.translation = root;
  Bone c;
  c.name = "sacroiliac";
  c.parent = 0;
  c.bind.translation = child;
  c.bind.scale = childScale;
  s.bones = {r, c};
  return s;
}

TEST(Retarget, R3_7_TheModelKeepsItsProportionsAndTheRootFollowsThePelvisHeight) {
  // Clips made on a figure whose root sits at y 1.0 and whose sacroiliac is 0.5 above it ...
  Timeline tl;
  auto clips = std::make_shared<SkeletonFile>();
  clips->skeleton = twoBones({0, 1.0f, 0}, {0, 0.5f, 0});
  ClipFile f;
  f.data = clips;
  tl.files.push_back(f);
  // ... played on a taller model: root at 1.2, sacroiliac 0.6 above, scaled 1.1.
  const Skeleton model = twoBones({0, 1.2f, 0}, {0, 0.6f, 0}, glm::vec3(1.1f));
  const Retarget r(tl, model, 0);
  EXPECT_NEAR(r.rootOffset().y, 0.2f, 1e-6);
  const glm::quat turn = glm::angleAxis(0.3f, glm::vec3(0, 1, 0)), bend = glm::angleAxis(0.4f, glm::vec3(1, 0, 0));
  Transform pose[2];
  pose[0].translation = {0.3f, 1.05f, -0.2f};  // the walk's root: forward and a little up
  pose[0].rotation = turn;
  pose[1].translation = {0, 0.5f, 0};  // the clip's own offset
  pose[1].rotation = bend;
  pose[1].scale = glm::vec3(1.0f);
  r.apply(pose, 2);
  // root: (0.3, 1.05 + 0.2, -0.2); its rotation kept
  EXPECT_NEAR(glm::length(pose[0].translation - glm::vec3(0.3f, 1.25f, -0.2f)), 0.0f, 1e-6);
  EXPECT_NEAR(glm::dot(pose[0].rotation, turn), 1.0f, 1e-6);
  // sacroiliac: the model's offset and scale, the clip's rotation
  EXPECT_NEAR(glm::length(pose[1].translation - glm::vec3(0, 0.6f, 0)), 0.0f, 1e-6);
  EXPECT_NEAR(glm::length(pose[1].scale - glm::vec3(1.1f)), 0.0f, 1e-6);
  EXPECT_NEAR(glm::dot(pose[1].rotation, bend), 1.0f, 1e-6);
}

TEST(Retarget, OnTheClipsOwnSkeletonNothingMoves) {
  Timeline tl;
  auto clips = std::make_shared<SkeletonFile>();
  clips->skeleton = twoBones({0, 1.0f, 0}, {0, 0.5f, 0});
  ClipFile f;
  f.data = clips;
  tl.files.push_back(f);
  const Retarget r(tl, clips->skeleton, 0);
  Transform pose[2];
  pose[0].translation = {0.3f, 1.05f, -0.2f};
  pose[1].translation = {0, 0.5f, 0};
  r.apply(pose, 2);
  EXPECT_EQ(pose[0].translation, glm::vec3(0.3f, 1.05f, -0.2f));
  EXPECT_EQ(pose[1].translation, glm::vec3(0, 0.5f, 0));
}

TEST(Retarget, WithoutARootNoBoneTranslates) {
  Timeline tl;
  const Skeleton model = twoBones({0, 1.2f, 0}, {0, 0.6f, 0});
  const Retarget r(tl, model, -1);
  Transform pose[2];
  pose[0].translation = {5, 5, 5};
  pose[1].translation = {5, 5, 5};
  r.apply(pose, 2);
  EXPECT_EQ(pose[0].translation, glm::vec3(0, 1.2f, 0));
  EXPECT_EQ(pose[1].translation, glm::vec3(0, 0.6f, 0));
}

TEST(Retarget, R3_7_OnAnSoaPoseTheSameRewriteAsInBoneOrder) {
  // Five bones in three SoA groups (root; sacroiliac; its three children), seven padding slots: the SoA form, rewritten
  // and read back, is the bone-order rewrite exactly; padding keeps what it held.
  Timeline tl;
  auto clips = std::make_shared<SkeletonFile>();
  clips->skeleton = twoBones({0, 1.0f, 0}, {0, 0.5f, 0});
  ClipFile f;
  f.data = clips;
  tl.files.push_back(f);
  Skeleton model = twoBones({0, 1.2f, 0}, {0, 0.6f, 0}, glm::vec3(1.1f));
  for (int i = 0; i < 3; ++i) {
    Bone b;
    b.name = "b" + std::to_string(i);
    b.parent = 1;  // three children of the sacroiliac
    b.bind.translation = {0.1f * float(i), 0.2f, 0.0f};
    b.bind.scale = glm::vec3(0.9f + 0.05f * float(i));
    model.bones.push_back(b);
  }
  const Retarget r(tl, model, 0);
  const SkeletonLayout layout(model);
  ASSERT_EQ(layout.groupCount(), 3u);
  Transform pose[5];
  for (int i = 0; i < 5; ++i) {
    pose[i].translation = {float(i) + 0.5f, -1.0f, 2.0f};
    pose[i].rotation = glm::angleAxis(0.1f * float(i + 1), glm::normalize(glm::vec3(1, float(i), 0.5f)));
    pose[i].scale = glm::vec3(3.0f);
  }
  SoaPose soa;
  layout.toSoa(pose, soa);
  for (size_t s = 0; s < 12; ++s)
    if (layout.boneAt(s) < 0) soa[s / 4].tx[s % 4] = 7.0f;  // padding: must stay
  r.apply(layout, soa);
  r.apply(pose, 5);
  Transform back[5];
  layout.fromSoa(soa, back);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(back[i].translation, pose[i].translation) << i;
    EXPECT_EQ(back[i].rotation, pose[i].rotation) << i;
    EXPECT_EQ(back[i].scale, pose[i].scale) << i;
  }
  for (size_t s = 0; s < 12; ++s)
    if (layout.boneAt(s) < 0) EXPECT_EQ(soa[s / 4].tx[s % 4], 7.0f) << s;
}

}  // namespace
