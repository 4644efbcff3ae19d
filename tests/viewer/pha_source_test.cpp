// A PHA program's skinning matrices, written by the player's SoA frame straight into the figure's
// uniform buffer (AnimationSource::skinningMatrices), equal the ones the figure computes from the
// source's local pose (Skeleton::toModel, then skinningPalette): converted Mira playing the sample
// Walks.pha, with the R3.7 retargeting PhaSource applies, in all four interpolations (R7.7).
#include "viewer/pha_source.h"
#include "viewer/cpu_skinning.h"

#include "pha/simd.h"

#include "tests/viewer/viewer_fixture.h"

#include <gtest/gtest.h>

namespace hanim::viewer {
namespace {

using namespace hanim::viewer::test;

TEST(PhaSource, SkinningMatricesEqualThoseOfThePose) {
  hanim::test::TempDir dir;
  const WalkingMira mira = convertMira(dir.path());
  if (!mira.skip.empty()) GTEST_SKIP() << mira.skip;
  ASSERT_EQ(mira.error, "");
#ifdef HANIM_PHA_SSE2
  const float same = 0.0f;  // the same IEEE operations in the same order (pha/simd.h)
#else
  const float same = 1e-5f;
#endif
  Diagnostics report;
  const ViewerModel model = loadModel(mira.mesh, {}, report);
  const Skeleton& sk = model.skeleton.skeleton;
  const size_t n = sk.bones.size();
  ASSERT_GT(n, 20u);
  ::setenv("HANIM_X3D2OGRE", HANIM_BINARY_DIR "/converters/x3d2ogre", 0);
  const std::string root = std::filesystem::path(mira.program).parent_path().string();
  const std::vector<Transform> bind = sk.bindModel();
  for (int i = 0; i < 4; ++i) {
    PlaySettings settings;
    settings.interpolation = Interpolation::fromIndex(i);
    std::unique_ptr<AnimationSource> src = makePhaSource({mira.program, root, "main"}, sk, settings);
    float worst = 0.0f;
    for (double t = 0.0; t < src->length(); t += 0.37) {
      std::vector<Transform> local, model;
      src->pose(t, local);
      const std::vector<Transform> poseModel = sk.toModel(local);
      std::vector<glm::mat4> want;
      skinningPalette(bind, poseModel, want);
      std::vector<glm::mat4> got(n + 1, glm::mat4(2.0f));
      ASSERT_TRUE(src->skinningMatrices(t, got.data(), model));
      ASSERT_EQ(model.size(), n);
      EXPECT_EQ(got[n], glm::mat4(2.0f)) << "wrote past the bones";
      for (size_t b = 0; b < n; ++b) {
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(got[b][c][r] - want[b][c][r]));
        worst = std::max(worst, glm::length(model[b].translation - poseModel[b].translation));
      }
    }
    EXPECT_LE(worst, same) << settings.interpolation.label();
  }
}

// R10.14: the HUD names, for the clip playing, the arguments of the procedures on its path; the
// entry's come from --arg (PhaProgramSpec::arguments).
TEST(PhaSource, HudShowsTheArgumentsOfTheClipsPath) {
  hanim::test::TempDir dir;
  const WalkingMira mira = convertMira(dir.path());
  if (!mira.skip.empty()) GTEST_SKIP() << mira.skip;
  ASSERT_EQ(mira.error, "");
  Diagnostics report;
  const ViewerModel model = loadModel(mira.mesh, {}, report);
  ::setenv("HANIM_X3D2OGRE", HANIM_BINARY_DIR "/converters/x3d2ogre", 0);
  const std::string root = std::filesystem::path(mira.program).parent_path().string();
  const std::string program = dir.path() + "/Args.pha";
  hanim::test::writeText(program,
                         "<?xml version=\"1.0\"?>\n<pha tickLength=\"0.5\"><load src=\"feet_movements1.Steps\"/>\n"
                         "<procedure name=\"walk\"><param name=\"steps\"/><repeat count=\"{steps}\">"
                         "<call name=\"left_step\" duration=\"1\"/></repeat></procedure>\n"
                         "<procedure name=\"main\"><param name=\"n\" default=\"2\"/><call name=\"walk\" duration=\"4\">"
                         "<arg name=\"steps\" value=\"{n + 1}\"/></call></procedure>\n</pha>\n");
  PhaProgramSpec spec{program, root, "main", {}, {{"n", "3"}}};
  std::unique_ptr<AnimationSource> src = makePhaSource(spec, model.skeleton.skeleton, PlaySettings{});
  const HudInfo info = src->info(0.1);
  ASSERT_EQ(info.playing.size(), 1u);
  EXPECT_EQ(info.playing[0].path, (std::vector<std::string>{"Args.main(n=3)", "Args.walk(steps=4)"}));
  EXPECT_NEAR(src->length(), 2.0, 1e-12);  // 4 ticks x 0.5 s
}

}  // namespace
}  // namespace hanim::viewer

namespace hanim::viewer {
namespace {

// With a PhaSourceCache the second source reads no clip file and binds no clip again, and plays
// exactly the poses of a source made without one; each skeleton and key format gets its own
// bindings.
TEST(PhaSource, ACacheKeepsClipFilesAndBindingsAndChangesNoPose) {
  hanim::test::TempDir dir;
  const test::WalkingMira mira = test::convertMira(dir.path());
  if (!mira.skip.empty()) GTEST_SKIP() << mira.skip;
  ASSERT_EQ(mira.error, "");
  Diagnostics report;
  const ViewerModel model = loadModel(mira.mesh, {}, report);
  const Skeleton& sk = model.skeleton.skeleton;
  ::setenv("HANIM_X3D2OGRE", HANIM_BINARY_DIR "/converters/x3d2ogre", 0);
  PhaProgramSpec spec{mira.program, std::filesystem::path(mira.program).parent_path().string(), "main"};
  const auto plain = makePhaSource(spec, sk, {});
  spec.cache = std::make_shared<PhaSourceCache>();
  const auto first = makePhaSource(spec, sk, {});
  const size_t read = spec.cache->clipFiles.misses();
  EXPECT_EQ(read, spec.cache->clipFiles.size());  // Walks.pha loads two clip files, Turns one more
  EXPECT_EQ(read, 3u);
  const size_t bound = spec.cache->bindings(sk)->size();
  EXPECT_GT(bound, 0u);
  const auto second = makePhaSource(spec, sk, {});
  EXPECT_EQ(spec.cache->clipFiles.misses(), read);
  EXPECT_EQ(spec.cache->clipFiles.hits(), read);
  EXPECT_EQ(spec.cache->bindings(sk)->size(), bound);
  EXPECT_EQ(spec.cache->dropUnused(), 0u);  // both sources still play them
  EXPECT_NE(spec.cache->bindings(sk, pha::RotationKeys::Quantized), spec.cache->bindings(sk));
  for (double t = 0.0; t < plain->length(); t += 0.53) {
    std::vector<Transform> a, b, c;
    plain->pose(t, a);
    first->pose(t, b);
    second->pose(t, c);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].translation, b[i].translation) << t;
      EXPECT_EQ(a[i].rotation, b[i].rotation) << t;
      EXPECT_EQ(b[i].translation, c[i].translation) << t;
      EXPECT_EQ(b[i].rotation, c[i].rotation) << t;
    }
  }
}

}  // namespace
}  // namespace hanim::viewer
