// BVH captures as PHA clip files (R4.4: .skeleton.xml, .skeleton, the X3D encodings, then .bvh),
// converted on load by the pha CLI's converter (cli::x3dClipLoader: bvh2hanim's humanoid, then
// x3d2ogre's clips): one clip named after the file, its length the capture's (frames - 1) x frame
// time, a track per joint under its H-Anim name.
#include "pha/cli/program.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "tests/converters/bvh2hanim/test_figure.h"
#include "tests/pha/support/pha_fixture.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::pha::test;

TEST(BvhClipFile, LoadsAsOneClipNamedAfterTheFileR4_4) {
  Root r;
  hanim::test::TestFigureOptions o;
  o.frames = 31;
  o.frameTime = 0.01;
  r.write("caps/Jump.bvh", hanim::test::testFigureBvh(o));
  r.write("M.pha", module("<load src=\"caps.Jump\"/>\n<procedure name=\"main\"><call name=\"Jump\" "
                          "duration=\"2\"/></procedure>",
                          0.5));
  LoadOptions lo;
  lo.x3dClips = pha::cli::x3dClipLoader();
  Diagnostics d;
  const Program p = loadProgram(r.path() + "/M.pha", lo, d);
  ASSERT_EQ(p.clipFiles.size(), 1u);
  EXPECT_EQ(p.clipFiles[0].source, "caps/Jump.bvh");
  ASSERT_TRUE(p.clipFiles[0].data) << d.format();
  const SkeletonFile& f = *p.clipFiles[0].data;
  ASSERT_EQ(f.clips.size(), 1u);
  EXPECT_EQ(f.clips[0].name, "Jump");
  EXPECT_NEAR(f.clips[0].length, 0.3, 1e-6);  // 30 frame times of 0.01 s
  EXPECT_GE(f.skeleton.find("humanoid_root"), 0);
  EXPECT_GE(f.skeleton.find("l_elbow"), 0);  // the Biovision LeftElbow
  EXPECT_NE(f.clips[0].track("l_shoulder"), nullptr);
  Diagnostics d2;
  const auto tl = link(p, {}, d2);
  ASSERT_TRUE(tl) << d2.format();
  ASSERT_EQ(tl->instances.size(), 1u);
  EXPECT_NEAR(tl->instances[0].rate, 0.3 / 1.0, 1e-6);  // its natural length played in 2 x 0.5 s
}

TEST(BvhClipFile, ComesLastInTheSearchOrderAndABadCaptureIsReportedAtTheLoadR4_4) {
  Root r;
  r.write("caps/Bad.bvh", "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 4 Xrotation\n");
  r.write("M.pha", module("<load src=\"caps.Bad\"/>\n<procedure name=\"main\"><call name=\"Bad\" "
                          "duration=\"1\"/></procedure>"));
  LoadOptions lo;
  lo.x3dClips = pha::cli::x3dClipLoader();
  Diagnostics d;
  const Program p = loadProgram(r.path() + "/M.pha", lo, d);
  const std::string e = d.format();
  EXPECT_NE(e.find("M.pha:3:1: error: clip file '" + r.path() + "/caps/Bad.bvh' cannot be used:"), std::string::npos)
      << e;
  EXPECT_NE(e.find("caps/Bad.bvh:5:10: note: CHANNELS 4: a joint has 0, 3 or 6 channels [bvh.channels]"),
            std::string::npos)
      << e;
  // an OGRE skeleton of the same name wins, and the choice is reported
  r.writeClips("caps/Bad.skeleton.xml", {swingClip("Bad", 1.0f, "l_hip", 10)});
  Diagnostics d2;
  const Program q = loadProgram(r.path() + "/M.pha", lo, d2);
  EXPECT_FALSE(d2.hasErrors()) << d2.format();
  EXPECT_NE(d2.format().find("is read from 'caps/Bad.skeleton.xml' (also present: 'caps/Bad.bvh')"), std::string::npos)
      << d2.format();
  ASSERT_EQ(q.clipFiles.size(), 1u);
  EXPECT_EQ(q.clipFiles[0].source, "caps/Bad.skeleton.xml");
}

// The pha program itself: `pha timeline` on a program whose clip file is a capture, and `pha bake`
// of a program calling a capture retargeted onto Tomas with bvh2hanim --model --clips-only (the
// clip file the manual describes) on Tomas, whose bake validates; `pha bake` of the capture itself
// on Tomas retargets it the same way.
TEST(BvhClipFile, ThePhaCommandPlaysCapturesAndRetargetedClipFiles) {
  Root r;
  hanim::test::TestFigureOptions o;
  o.frames = 11;
  o.amplitude = 15.0;
  r.write("caps/Swing.bvh", hanim::test::testFigureBvh(o));
  r.write("M.pha", module("<load src=\"caps.Swing\"/>\n<procedure name=\"main\"><call name=\"Swing\" "
                          "duration=\"2\"/></procedure>",
                          0.5));
  hanim::test::RunResult t = hanim::test::run({phaBinary(), "timeline", r.path() + "/M.pha"});
  EXPECT_EQ(t.exitCode, 0) << t.err;
  EXPECT_NE(t.out.find("Swing"), std::string::npos) << t.out;

  const std::string tools = std::string(HANIM_BINARY_DIR) + "/converters/";
  const std::string tomas = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/Tomas.x3d";
  t = hanim::test::run({tools + "bvh2hanim", r.path() + "/caps/Swing.bvh", "-o", r.path() + "/onTomas", "--model",
                        tomas, "--clips-only"});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  r.write("T.pha", module("<load src=\"onTomas.Swing\"/>\n<procedure name=\"main\"><call name=\"Swing\" "
                          "duration=\"2\"/></procedure>",
                          0.5));
  t = hanim::test::run({phaBinary(), "bake", r.path() + "/T.pha", "--model", tomas, "-o", r.path() + "/baked.x3d"});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  t = hanim::test::run({tools + "hanim-validate", r.path() + "/baked.x3d"});
  EXPECT_EQ(t.exitCode, 0) << t.out << t.err;
  // pha bake retargets a .bvh clip file onto its --model itself: the same bake as from the clip
  // file bvh2hanim --model wrote, given under the same name to the same program
  Root via;
  std::filesystem::create_directories(via.path() + "/caps");
  std::filesystem::copy_file(r.path() + "/onTomas/Swing.x3d", via.path() + "/caps/Swing.x3d");
  via.write("M.pha", hanim::test::readText(r.path() + "/M.pha"));
  t = hanim::test::run({phaBinary(), "bake", r.path() + "/M.pha", "--model", tomas, "-o", r.path() + "/direct.x3d"});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  t = hanim::test::run({phaBinary(), "bake", via.path() + "/M.pha", "--model", tomas, "-o", via.path() + "/via.x3d"});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  EXPECT_TRUE(hanim::test::readText(r.path() + "/direct.x3d") == hanim::test::readText(via.path() + "/via.x3d"));
}
