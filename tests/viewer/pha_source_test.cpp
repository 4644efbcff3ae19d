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
