// BVH captures as PHA clip files (R4.4: .skeleton.xml, .skeleton, the X3D encodings, then .bvh),
// converted on load by the pha CLI's converter (cli::x3dClipLoader: bvh2hanim's humanoid, then
// x3d2ogre's clips): one clip named after the file, its length the capture's (frames - 1) x frame
// time, a track per joint under its H-Anim name.
#include "pha/cli/program.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "tests/converters/bvh2hanim/test_figure.h"
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>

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
