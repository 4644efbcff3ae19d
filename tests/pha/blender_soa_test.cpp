// The player's SoA frame (Blender::pose / modelPose) against its scalar reference
// (referencePose / referenceModelPose) on random programs: random skeletons and clips, sequences
// with automatic, given and no transitions, parallels with masked and weighted branches (§9),
// all three blend modes (R7.4), NLERP/SLERP and linear/spline (R7.7), root motion on and off (§8),
// exact and quantised keys; times forwards at 60 Hz, backwards and at random. With SSE2 both
// paths perform the same IEEE operations in the same order and must agree to the bit.
#include "pha/blender.h"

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
constexpr float kSameResult = 1e-5f;
#endif

Timeline randomProgram(std::mt19937& rng, const Skeleton& s) {
  TimelineBuilder b;
  std::vector<uint32_t> clips;
  const int n = 2 + int(rng() % 4);
  for (int i = 0; i < n; ++i) clips.push_back(b.clip(randomClip(rng, s, "clip" + std::to_string(i))));
  std::uniform_real_distribution<double> len(0.3, 2.0), given(0.05, 1.0), weight(0.0, 1.0);
  auto transition = [&]() -> std::optional<double> {
    switch (rng() % 3) {
      case 0:
        return std::nullopt;  // automatic (R7.3)
      case 1:
        return 0.0;  // none
      default:
        return given(rng);  // given, maybe clamped (R7.5)
    }
  };
  const int before = 1 + int(rng() % 3);
  for (int i = 0; i < before; ++i) b.play(clips[rng() % clips.size()], len(rng), transition());
  if (rng() % 2 == 0) {  // a parallel of two branches on random joints, the second maybe weighted
    b.parallel(1.5);
    for (int br = 0; br < 2; ++br) {
      std::vector<std::string> joints;
      for (int j = 0; j < 1 + int(rng() % 3); ++j) joints.push_back(s.bones[rng() % s.bones.size()].name);
      const uint32_t lane = b.branch(joints, br == 1 && rng() % 2 ? weight(rng) : -1.0);
      for (int k = 0; k < 1 + int(rng() % 2); ++k)
        b.play(clips[rng() % clips.size()], len(rng) * 0.5, transition(), lane);
    }
    b.endParallel();
  }
  const int after = 1 + int(rng() % 3);
  for (int i = 0; i < after; ++i) b.play(clips[rng() % clips.size()], len(rng), transition());
  b.setMode(1 + int(rng() % 3));
  return b.build();
}

TEST(BlenderSoa, MatchesTheScalarReferenceOnRandomPrograms) {
  std::mt19937 rng(424242);
  for (int round = 0; round < 40; ++round) {
    Skeleton s = randomSkeleton(rng, 2 + rng() % 30);
    if (rng() % 2) s.bones[0].name = "humanoid_root";  // the root-motion bone by name, else the first root
    const Timeline tl = randomProgram(rng, s);
    BlendSettings settings;
    if (rng() % 3 == 0) settings.interpolation.rotation = RotationInterpolation::Slerp;
    if (rng() % 3 == 0) settings.interpolation.translation = TranslationInterpolation::Spline;
    if (rng() % 3 == 0) settings.rootMotion = RootMotion::Absolute;
    if (rng() % 5 == 0) settings.transitions = false;
    if (rng() % 4 == 0) settings.transition.pairOnly = true;
    if (rng() % 3 == 0) settings.rotationKeys = RotationKeys::Quantized;
    SCOPED_TRACE("round " + std::to_string(round));
    Blender fast(tl, s, settings), reference(tl, s, settings);
    const double d = fast.duration();
    std::vector<double> times;
    for (double t = -0.1; t <= d + 0.1; t += 1.0 / 60.0) times.push_back(t);  // forwards
    for (double t = d; t >= 0.0; t -= 0.37) times.push_back(t);               // backwards
    std::uniform_real_distribution<double> any(0.0, d);
    for (int i = 0; i < 100; ++i) times.push_back(any(rng));  // random access
    for (const TransitionInfo& tr : fast.transitions()) {     // window edges
      times.push_back(tr.begin);
      times.push_back(tr.end);
      times.push_back(tr.joint);
    }
    Pose a(s.bones.size()), b(s.bones.size()), ma(s.bones.size()), mb(s.bones.size());
    float worst = 0.0f;
    for (double t : times) {
      fast.pose(t, a.data());
      reference.referencePose(t, b.data());
      fast.modelPose(t, ma.data());
      reference.referenceModelPose(t, mb.data());
      for (size_t i = 0; i < s.bones.size(); ++i) {
        worst = std::max({worst, maxDifference(a[i], b[i]), maxDifference(ma[i], mb[i])});
        ASSERT_LE(maxDifference(a[i], b[i]), kSameResult) << "bone " << i << " at t=" << t;
        ASSERT_LE(maxDifference(ma[i], mb[i]), kSameResult) << "model, bone " << i << " at t=" << t;
      }
    }
    EXPECT_LE(worst, kSameResult);
  }
}

// clipPose (R11.2 "play one low-level clip") samples with the SoA path; the reference is the
// scalar sampler on the bind pose.
TEST(BlenderSoa, ClipPoseMatchesTheScalarSampler) {
  std::mt19937 rng(8);
  const Skeleton s = randomSkeleton(rng, 25);
  const Timeline tl = randomProgram(rng, s);
  Blender p(tl, s);
  for (uint32_t c = 0; c < tl.clips.size(); ++c) {
    const BoundClip bound(*tl.clips[c].clip, s);
    for (double t = 0.0; t <= 1.5; t += 0.05) {
      Pose got(s.bones.size()), want = s.bindLocal();
      p.clipPose(c, t, got.data());
      SampleCursor cursor;
      bound.referenceSample(float(t), {}, cursor, want.data());
      for (size_t i = 0; i < got.size(); ++i) ASSERT_LE(maxDifference(got[i], want[i]), kSameResult) << i << " " << t;
    }
  }
}

// A crowd on one clip library: Blenders of different programs bind each clip once through a
// shared cache and pose exactly as Blenders that bind their own; a cache for another skeleton or
// key format is refused.
TEST(BlenderSoa, ClipCacheSharesBindingsBetweenPlayers) {
  std::mt19937 rng(31);
  const Skeleton s = randomSkeleton(rng, 20);
  TimelineBuilder b1, b2;
  std::vector<Clip> library;
  for (int i = 0; i < 3; ++i) library.push_back(randomClip(rng, s, "lib" + std::to_string(i)));
  // two programs over the same clip data: one file shared by both timelines
  Timeline t1 = [&] {
    for (const Clip& c : library) b1.clip(c);
    b1.play(0, 1.0);
    b1.play(2, 0.8, 0.3);
    b1.play(1, 1.2);
    return b1.build();
  }();
  Timeline t2 = t1;  // the same clip file, another program: the clips in another order and timing
  std::swap(t2.instances[0].clip, t2.instances[2].clip);
  auto cache = std::make_shared<BoundClipCache>(s);
  BlendSettings shared;
  shared.clipCache = cache;
  Blender a(t1, s, shared), b(t2, s, shared), ownA(t1, s), ownB(t2, s);
  EXPECT_EQ(cache->size(), 3u);  // bound once for both
  Pose x(s.bones.size()), y(s.bones.size());
  for (double t = 0.0; t <= a.duration(); t += 0.05) {
    a.modelPose(t, x.data());
    ownA.modelPose(t, y.data());
    for (size_t i = 0; i < x.size(); ++i) ASSERT_EQ(x[i], y[i]) << i << " at " << t;
    b.modelPose(t, x.data());
    ownB.modelPose(t, y.data());
    for (size_t i = 0; i < x.size(); ++i) ASSERT_EQ(x[i], y[i]) << i << " at " << t;
  }
  BlendSettings quantized = shared;
  quantized.rotationKeys = RotationKeys::Quantized;
  EXPECT_THROW(Blender(t1, s, quantized), std::invalid_argument);
  Skeleton other = s;
  other.bones[1].bind.translation.x += 1.0f;
  EXPECT_THROW(Blender(t1, other, shared), std::invalid_argument);
}

}  // namespace
