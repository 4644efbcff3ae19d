// The SoA sampler (BoundClip::sample, four tracks at a time through a SoaCursor) against the
// scalar reference (BoundClip::referenceSample, one track at a time) and core's own sampler:
// random clips with steps, sign flips (R7.8), keys not starting at 0, single keys, and the cursor
// driven forwards, backwards, round a loop and at random. With SSE2 the two paths perform the same
// IEEE operations in the same order, so they must agree to the bit; elsewhere to 1e-6.
#include "pha/sampler.h"

#include "pha/simd.h"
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

// The SoA sample at t (through `cursor`) as transforms by bone.
Pose soaSample(const BoundClip& c, const SkeletonLayout& layout, float t, Interpolation in, SoaCursor& cursor) {
  SoaPose soa(layout.groupCount());
  c.sample(t, in, cursor, soa);
  Pose p(layout.size());
  layout.fromSoa(soa, p.data());
  return p;
}

// The reference sample at t on the bind pose.
Pose referenceSample(const BoundClip& c, const Skeleton& s, float t, Interpolation in, SampleCursor& cursor) {
  Pose p = s.bindLocal();
  c.referenceSample(t, in, cursor, p.data());
  return p;
}

void expectSameAtAllTimes(std::mt19937& rng, const Skeleton& s, const Clip& clip, RotationKeys keys, Interpolation in) {
  const SkeletonLayout layout(s);
  const BoundClip c(clip, s, layout, nullptr, keys);
  SoaCursor cursor;  // one cursor for the whole walk: forwards, every key time, backwards, loops, jumps
  SampleCursor ref = c.makeCursor();
  float worst = 0.0f;
  for (float t : probeTimes(rng, clip)) {
    const Pose a = soaSample(c, layout, t, in, cursor);
    const Pose b = referenceSample(c, s, t, in, ref);
    SoaCursor fresh;  // and the same from a cursor that has seen nothing: a pose depends on t only
    const Pose f = soaSample(c, layout, t, in, fresh);
    for (size_t bone = 0; bone < s.bones.size(); ++bone) {
      worst = std::max(worst, maxDifference(a[bone], b[bone]));
      ASSERT_EQ(maxDifference(a[bone], f[bone]), 0.0f) << "bone " << bone << " at t=" << t;
      ASSERT_LE(maxDifference(a[bone], b[bone]), kSameResult) << "bone " << bone << " at t=" << t;
    }
  }
  EXPECT_LE(worst, kSameResult);
}

TEST(SoaSampler, MatchesTheScalarReferenceOnRandomClips) {
  std::mt19937 rng(20261222);
  for (int round = 0; round < 60; ++round) {
    const Skeleton s = randomSkeleton(rng, 1 + rng() % 40);
    const Clip clip = randomClip(rng, s, "c" + std::to_string(round));
    Interpolation in;
    in.rotation = round % 3 == 1 ? RotationInterpolation::Slerp : RotationInterpolation::Nlerp;
    in.translation = round % 4 == 2 ? TranslationInterpolation::Spline : TranslationInterpolation::Linear;
    SCOPED_TRACE("round " + std::to_string(round));
    expectSameAtAllTimes(rng, s, clip, RotationKeys::Exact, in);
    expectSameAtAllTimes(rng, s, clip, RotationKeys::Quantized, in);
  }
}

// Core's sampler (core/clip.h, a binary search per call, hold before/after, NLERP) is a third,
// independent path; it normalises keys only implicitly, so within 1e-5.
TEST(SoaSampler, MatchesCoreSampler) {
  std::mt19937 rng(7);
  for (int round = 0; round < 20; ++round) {
    const Skeleton s = randomSkeleton(rng, 2 + rng() % 20);
    Clip clip = randomClip(rng, s, "c");
    for (Track& tr : clip.tracks)  // core does not sort: give it sorted keys (the binder sorts stably)
      std::stable_sort(tr.keys.begin(), tr.keys.end(), [](const Key& a, const Key& b) { return a.time < b.time; });
    const SkeletonLayout layout(s);
    const BoundClip c(clip, s, layout);
    SoaCursor cursor;
    for (float t : probeTimes(rng, clip)) {
      const Pose a = soaSample(c, layout, t, {}, cursor);
      const Pose ref = samplePose(clip, s, t);
      for (size_t b = 0; b < s.bones.size(); ++b) {
        ASSERT_LT(gapDeg(a[b].rotation, ref[b].rotation), 1e-3) << b << " at " << t;
        ASSERT_LT(glm::length(a[b].translation - ref[b].translation), 1e-5f) << b << " at " << t;
        ASSERT_LT(glm::length(a[b].scale - ref[b].scale), 1e-5f) << b << " at " << t;
      }
    }
  }
}

// Hand-worked: a step (two keys at 0.5 s), a clip whose keys start at 0.2 s, a single key, and
// keys stored as -q; the cursor run forwards, then back, then looped.
TEST(SoaSampler, StepsLateStartsSingleKeysAndFlips) {
  const Skeleton s = smallSkeleton();
  Clip c;
  c.name = "edges";
  c.length = 1.0f;
  // l_knee: 0 deg at 0.2 s, 40 deg at 0.5 s, a step to 80 deg at 0.5 s, 80 deg at 1 s
  c.tracks.push_back(rotXTrack("l_knee", {{0.2f, 0.0}, {0.5f, 40.0}, {0.5f, 80.0}, {1.0f, 80.0}}));
  // l_elbow: one key, 30 deg
  c.tracks.push_back(rotXTrack("l_elbow", {{0.7f, 30.0}}));
  // r_elbow: 0 -> 100 deg over [0, 1] with the last key stored as -q
  c.tracks.push_back(rotXTrack("r_elbow", {{0.0f, 0.0}, {1.0f, 100.0}}));
  c.tracks.back().keys[1].pose.rotation = -c.tracks.back().keys[1].pose.rotation;
  const SkeletonLayout layout(s);
  const BoundClip b(c, s, layout);
  const int knee = s.find("l_knee"), elbow = s.find("l_elbow"), relbow = s.find("r_elbow");
  SoaCursor cursor;
  auto at = [&](float t) { return soaSample(b, layout, t, {}, cursor); };
  for (int pass = 0; pass < 2; ++pass) {  // the second pass re-enters every interval from a later one
    EXPECT_NEAR(angleDeg(at(0.0f)[size_t(knee)].rotation), 0.0, 1e-4);  // before the first key: held
    EXPECT_NEAR(angleDeg(at(0.35f)[size_t(knee)].rotation), 20.0,
                1e-3);  // halfway 0 -> 40 (NLERP = SLERP at the middle)
    EXPECT_NEAR(angleDeg(at(std::nextafter(0.5f, 0.0f))[size_t(knee)].rotation), 40.0, 1e-3);
    EXPECT_NEAR(angleDeg(at(0.5f)[size_t(knee)].rotation), 80.0, 1e-4);  // at the step: the later key
    EXPECT_NEAR(angleDeg(at(0.9f)[size_t(knee)].rotation), 80.0, 1e-4);
    EXPECT_NEAR(angleDeg(at(0.1f)[size_t(elbow)].rotation), 30.0, 1e-4);  // single key: everywhere
    EXPECT_NEAR(angleDeg(at(5.0f)[size_t(elbow)].rotation), 30.0, 1e-4);
    // the flipped key turns the short way: 50 deg at the middle (the long way would be 130)
    EXPECT_NEAR(angleDeg(at(0.5f)[size_t(relbow)].rotation), 50.0, 1e-3);
  }
  // backwards and around a loop: every 60 Hz frame of three loops, the cursor kept
  for (int loop = 0; loop < 3; ++loop)
    for (int f = 60; f >= 0; f -= loop == 1 ? 7 : 1) {
      const float t = float(f) / 60.0f;
      SoaCursor fresh;
      const Pose a = at(t), x = soaSample(b, layout, t, {}, fresh);
      for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(maxDifference(a[i], x[i]), 0.0f) << i << " at " << t;
    }
}

// R3.7: a track whose translation and scale never change stores one of each; a track that moves
// stores them per key. Both sample to their keys.
TEST(SoaSampler, RotationOnlyTracksStoreOneTranslation) {
  const Skeleton s = smallSkeleton();
  Clip c;
  c.name = "walk";
  c.length = 1.0f;
  c.tracks.push_back(rotXTrack("l_knee", {{0.0f, 0.0}, {1.0f, 40.0}}, glm::vec3(0.0f, -0.4f, 0.0f)));
  Track root = rotXTrack("humanoid_root", {{0.0f, 0.0}, {1.0f, 0.0}}, glm::vec3(0.0f, 0.9f, 0.0f));
  root.keys[1].pose.translation.z = 0.7f;
  c.tracks.push_back(root);
  const SkeletonLayout layout(s);
  const BoundClip b(c, s, layout);
  EXPECT_FALSE(b.translates(size_t(b.trackOf(s.find("l_knee")))));
  EXPECT_TRUE(b.translates(size_t(b.trackOf(s.find("humanoid_root")))));
  SoaCursor cursor;
  const Pose p = soaSample(b, layout, 0.5f, {}, cursor);
  EXPECT_EQ(p[size_t(s.find("l_knee"))].translation, glm::vec3(0.0f, -0.4f, 0.0f));
  EXPECT_NEAR(p[size_t(s.find("humanoid_root"))].translation.z, 0.35f, 1e-6f);
  EXPECT_EQ(b.key(size_t(b.trackOf(s.find("l_knee"))), 1).translation, glm::vec3(0.0f, -0.4f, 0.0f));
}

// The quantisation bound (pha/sampler.h, docs/blending.md): each component rounded to 1/32767
// moves a key by at most 2 asin(|e|) with |e| <= 2 / 65534 (0.0035 deg), and a sample between two
// keys less than 180 deg apart by at most 2 |e| / cos(45 deg) (0.00495 deg).
TEST(SoaSampler, QuantizedKeysStayWithinTheStatedBound) {
  std::mt19937 rng(99);
  double worstKey = 0.0, worstSample = 0.0;
  for (int round = 0; round < 40; ++round) {
    const Skeleton s = randomSkeleton(rng, 1 + rng() % 30);
    const Clip clip = randomClip(rng, s, "q", 179.0);
    const SkeletonLayout layout(s);
    const BoundClip exact(clip, s, layout), quantized(clip, s, layout, nullptr, RotationKeys::Quantized);
    for (size_t tr = 0; tr < exact.trackCount(); ++tr)
      for (size_t k = 0; k < exact.keyCount(tr); ++k)
        worstKey = std::max(worstKey, gapDeg(exact.key(tr, k).rotation, quantized.key(tr, k).rotation));
    SoaCursor ce, cq;
    for (float t : probeTimes(rng, clip)) {
      const Pose a = soaSample(exact, layout, t, {}, ce), b = soaSample(quantized, layout, t, {}, cq);
      for (size_t i = 0; i < a.size(); ++i) worstSample = std::max(worstSample, gapDeg(a[i].rotation, b[i].rotation));
    }
  }
  EXPECT_LE(worstKey, 0.0035);
  EXPECT_LE(worstSample, 0.005);
  EXPECT_GT(worstSample, 0.0);  // the keys were quantised
}

}  // namespace
