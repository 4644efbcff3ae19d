// A PHA program's skinning matrices, written by the player's SoA frame straight into the figure's
// uniform buffer (AnimationSource::skinningMatrices), equal the ones the figure computes from the
// source's local pose (Skeleton::toModel, then skinningPalette): converted Mira playing the sample
// Walks.pha, with the R3.7 retargeting PhaSource applies, in all four interpolations (R7.7).
#include "viewer/pha_source.h"
#include "viewer/cpu_skinning.h"

#include "pha/simd.h"

#include "core/ogre_xml.h"
#include "core/quaternion.h"
#include "tests/converters/bvh2hanim/test_figure.h"
#include "tests/viewer/viewer_fixture.h"

#include <gtest/gtest.h>

#include <cmath>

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

/// The angle between two rotations, radians (core's, in doubles: 2 acos of a float dot product
/// cannot tell rotations apart below 7e-4 rad).
double angleBetween(const glm::quat& a, const glm::quat& b) {
  return hanim::angleBetween(glm::dquat(a), glm::dquat(b));
}

// A program calling a motion capture (R4.4: caps/Swing.bvh) plays in the viewer as `pha bake
// --model` bakes it for the same model: the viewer runs bvh2hanim with the figure's skeleton as its
// --model and x3d2ogre on the result (viewer/x3d_clip_tool.h), pha converts in memory. At every key
// of the bake (the capture's frames on program time) every baked bone has the viewer's rotation and
// translation. The two differ only by float rounding: the viewer reads the clip from x3d2ogre's
// .skeleton.xml (keys as %.9g deltas from the bind pose), and the bake is read back from its own.
TEST(PhaSource, ACaptureClipFilePlaysAsPhaBakeBakesItR4_4) {
  hanim::test::TempDir dir;
  const WalkingMira mira = convertMira(dir.path());
  if (!mira.skip.empty()) GTEST_SKIP() << mira.skip;
  ASSERT_EQ(mira.error, "");
  const std::string bin = HANIM_BINARY_DIR, pha = bin + "/pha/pha";
  if (!hanim::test::fileExists(bin + "/converters/bvh2hanim") || !hanim::test::fileExists(pha))
    GTEST_SKIP() << "bvh2hanim or pha missing";
  ::setenv("HANIM_X3D2OGRE", HANIM_BINARY_DIR "/converters/x3d2ogre", 0);
  ::setenv("HANIM_BVH2HANIM", HANIM_BINARY_DIR "/converters/bvh2hanim", 0);
  hanim::test::TestFigureOptions capture;
  capture.frames = 21;
  capture.amplitude = 30.0;
  std::filesystem::create_directories(dir.path() + "/prog/caps");
  hanim::test::writeText(dir.path() + "/prog/caps/Swing.bvh", hanim::test::testFigureBvh(capture));
  const std::string program = dir.path() + "/prog/M.pha";
  hanim::test::writeText(program,
                         "<?xml version=\"1.0\"?>\n<pha tickLength=\"0.5\"><load src=\"caps.Swing\"/>\n"
                         "<procedure name=\"main\"><call name=\"Swing\" duration=\"3\"/></procedure>\n</pha>\n");
  const std::string baked = dir.path() + "/baked.skeleton.xml";
  const hanim::test::RunResult bake = hanim::test::run({pha, "bake", program, "--model", mira.mesh, "-o", baked});
  ASSERT_EQ(bake.exitCode, 0) << bake.err;
  const SkeletonFile want = readSkeletonXmlFile(baked);
  ASSERT_EQ(want.clips.size(), 1u);
  const Clip& clip = want.clips[0];

  Diagnostics report;
  const ViewerModel model = loadModel(mira.mesh, {}, report);
  const Skeleton& sk = model.skeleton.skeleton;
  std::unique_ptr<AnimationSource> src = makePhaSource({program, dir.path() + "/prog", "main"}, sk, PlaySettings{});
  EXPECT_NEAR(src->length(), clip.length, 1e-5);  // 3 ticks x 0.5 s
  double worstAngle = 0.0, worstMove = 0.0, turned = 0.0;
  size_t keys = 0;
  std::vector<Transform> local;
  for (const Track& track : clip.tracks) {
    const int b = sk.find(track.bone);
    ASSERT_GE(b, 0) << track.bone;
    for (const Key& k : track.keys) {
      src->pose(k.time, local);
      ASSERT_EQ(local.size(), sk.bones.size());
      worstAngle = std::max(worstAngle, angleBetween(local[size_t(b)].rotation, k.pose.rotation));
      worstMove = std::max(worstMove, double(glm::length(local[size_t(b)].translation - k.pose.translation)));
      turned = std::max(turned, angleBetween(k.pose.rotation, sk.bones[size_t(b)].bind.rotation));
      ++keys;
    }
  }
  EXPECT_GT(keys, 20u * 10u);              // the capture's 21 frames on a dozen bones and more
  EXPECT_GT(turned, 20.0 * M_PI / 180.0);  // the capture moves the figure (30 degree swings)
  EXPECT_LE(worstAngle, 1e-5);             // radians
  EXPECT_LE(worstMove, 1e-5);              // metres
}

// A capture the converter rejects fails the program's load with bvh2hanim's error as its note, at
// the capture's line and column, as `pha` reports it (tests/pha/bvh_clip_test.cpp).
TEST(PhaSource, ABadCaptureFailsTheLoadWithTheConvertersLineR4_4) {
  const std::string bin = HANIM_BINARY_DIR;
  if (!hanim::test::fileExists(bin + "/converters/bvh2hanim")) GTEST_SKIP() << "bvh2hanim missing";
  ::setenv("HANIM_X3D2OGRE", HANIM_BINARY_DIR "/converters/x3d2ogre", 0);
  ::setenv("HANIM_BVH2HANIM", HANIM_BINARY_DIR "/converters/bvh2hanim", 0);
  hanim::test::TempDir dir;
  std::filesystem::create_directories(dir.path() + "/caps");
  hanim::test::writeText(dir.path() + "/caps/Bad.bvh", "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 4 Xrotation\n");
  const std::string program = dir.path() + "/M.pha";
  hanim::test::writeText(program,
                         "<?xml version=\"1.0\"?>\n<pha tickLength=\"1\">\n<load src=\"caps.Bad\"/>\n"
                         "<procedure name=\"main\"><call name=\"Bad\" duration=\"1\"/></procedure>\n</pha>\n");
  const Mannequin m = makeMannequin(MannequinDetail::small(), {0.25f, 0.35f, 0.75f}, {0.85f, 0.65f, 0.5f});
  try {
    makePhaSource({program, dir.path(), "main"}, m.skeleton, PlaySettings{});
    FAIL() << "no error";
  } catch (const SourceError& e) {
    const std::string text = e.diagnostics.format();
    EXPECT_NE(text.find(program + ":3:1: error: clip file '" + dir.path() + "/caps/Bad.bvh' cannot be used:"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find(dir.path() + "/caps/Bad.bvh:5:10: note: CHANNELS 4: a joint has 0, 3 or 6 channels "
                                     "[bvh.channels]"),
              std::string::npos)
        << text;
  }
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
