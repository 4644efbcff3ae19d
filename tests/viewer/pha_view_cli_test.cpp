// The pha-view program (architecture.md §4): off-screen pictures and frame sequences on the
// sample program, exit statuses, no partial or replaced output; and a converted corpus humanoid
// playing the sample walk.
#include "tests/converters/bvh2hanim/test_figure.h"
#include "tests/viewer/viewer_fixture.h"

#include "viewer/pha_source.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <filesystem>

namespace hanim::viewer::test {
namespace {

using hanim::test::fileExists;
using hanim::test::listDir;
using hanim::test::readText;
using hanim::test::run;
using hanim::test::TempDir;
using hanim::test::writeText;

const std::string kPhaView = std::string(HANIM_BINARY_DIR) + "/viewer/pha-view";
const std::string kWalks = std::string(HANIM_SOURCE_DIR) + "/samples/programs/Walks.pha";

// Distinct colours of a PNG, read back with VTK's reader (an independent decoder of our output).
size_t distinctColours(const std::string& png, int* w = nullptr, int* h = nullptr) {
  vtkNew<vtkPNGReader> r;
  r->SetFileName(png.c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  int d[3];
  img->GetDimensions(d);
  if (w) *w = d[0];
  if (h) *h = d[1];
  std::vector<uint32_t> c;
  const auto* p = static_cast<const uint8_t*>(img->GetScalarPointer());
  const int n = img->GetNumberOfScalarComponents();
  for (int i = 0; i < d[0] * d[1]; ++i)
    c.push_back(uint32_t(p[i * n]) << 16 | uint32_t(p[i * n + 1]) << 8 | p[i * n + 2]);
  std::sort(c.begin(), c.end());
  return size_t(std::unique(c.begin(), c.end()) - c.begin());
}

TEST(PhaViewCli, ScreenshotOfTheSampleProgramMidWalk) {
  if (!fileExists(kWalks)) GTEST_SKIP() << "samples missing";
  requireDisplay();
  TempDir dir;
  const std::string mesh = writeMannequin(dir.path());
  const std::string out = dir.file("walk.png");
  const auto r =
      run({kPhaView, kWalks, "--model", mesh, "--offscreen", "--time", "3", "--screenshot", out, "--size", "320x240"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + out), std::string::npos);
  int w = 0, h = 0;
  EXPECT_GT(distinctColours(out, &w, &h), 200u);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  // an existing output is never replaced without --force, and stays as it was
  const std::string before = readText(out);
  const auto again =
      run({kPhaView, kWalks, "--model", mesh, "--offscreen", "--time", "5", "--screenshot", out, "--size", "320x240"});
  EXPECT_EQ(again.exitCode, 2);  // the suite's output policy (core/output_policy.h)
  EXPECT_NE(again.err.find(out + ": error: the output exists; use --force to replace it [io.exists]"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(readText(out), before);
  EXPECT_EQ(listDir(dir.path()).size(), 4u);  // mesh, skeleton, material, png: no temporary left
}

TEST(PhaViewCli, SampleConfigWithTheModelGivenAsOption) {
  const std::string config = std::string(HANIM_SOURCE_DIR) + "/samples/programs/pha.config.xml";
  if (!fileExists(config)) GTEST_SKIP() << "samples missing";
  requireDisplay();
  TempDir dir;
  const std::string mesh = writeMannequin(dir.path());
  // the config names Walks.pha (file) and mode 2; --model wins over its `model` (R11.4)
  const auto r = run({kPhaView, config, "--model", mesh, "--offscreen", "--time", "1", "--screenshot",
                      dir.file("c.png"), "--size", "160x120"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fileExists(dir.file("c.png")));
}

// The built samples (samples/build.cmake): the config's model Mira is found through
// resources.cfg, and the same folder again as the mesh's own folder; each .material file is read
// once, so no material is "defined again" (material.duplicate).
TEST(PhaViewCli, TheSampleModelsMaterialsAreReadOnce) {
  const std::string built = std::string(HANIM_BINARY_DIR) + "/samples";
  if (!fileExists(built + "/programs/pha.config.xml") || !fileExists(built + "/humanoids/Mira.mesh.xml"))
    GTEST_SKIP() << "built samples missing";
  requireDisplay();
  TempDir dir;
  for (const std::vector<std::string>& model :
       {std::vector<std::string>{}, std::vector<std::string>{"--model", built + "/humanoids/Mira.mesh.xml"}}) {
    std::vector<std::string> argv = {kPhaView,
                                     built + "/programs/pha.config.xml",
                                     "--offscreen",
                                     "--time",
                                     "1",
                                     "--screenshot",
                                     dir.file("m.png"),
                                     "--size",
                                     "160x120",
                                     "--force"};
    argv.insert(argv.end(), model.begin(), model.end());
    const auto r = run(argv);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("defined again"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("material.duplicate"), std::string::npos) << r.err;
  }
}

TEST(PhaViewCli, FramesOfAFragment) {
  requireDisplay();
  TempDir dir;
  const std::string mesh = writeMannequin(dir.path());
  const std::string frames = dir.file("frames");
  // the mannequin's own walk (no program: its first animation), 0.2..0.7 s at 10 fps = 5 frames
  const auto r = run({kPhaView, "--model", mesh, "--frames", frames, "--fps", "10", "--from", "0.2", "--to", "0.7",
                      "--size", "160x120"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::vector<std::string> files = listDir(frames);
  std::sort(files.begin(), files.end());
  const bool ffmpeg = std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
  std::vector<std::string> want{"frame_00000.png", "frame_00001.png", "frame_00002.png", "frame_00003.png",
                                "frame_00004.png"};
  if (ffmpeg) want.insert(want.begin(), "animation.mp4");
  EXPECT_EQ(files, want);
  if (!ffmpeg) {
    EXPECT_NE(r.out.find("note: ffmpeg is not installed"), std::string::npos) << r.out;
  }
  EXPECT_NE(readText(frames + "/frame_00000.png"), readText(frames + "/frame_00002.png"));
}

// The video is made by running ffmpeg with an argument vector: a stand-in ffmpeg on PATH records
// the arguments it gets (a folder with a space and a quote reaches it as one argument) and writes
// the temporary output, which pha-view renames to animation.mp4.
TEST(PhaViewCli, FramesAreEncodedByFfmpegRunWithoutAShell) {
  requireDisplay();
  TempDir dir;
  const std::string mesh = writeMannequin(dir.path());
  const std::string bin = dir.file("bin");
  std::filesystem::create_directories(bin);
  writeText(bin + "/ffmpeg",
            "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\" >> \"$FAKE_FFMPEG_LOG\"; done\n"
            "for a in \"$@\"; do last=\"$a\"; done\necho video > \"$last\"\n");
  std::filesystem::permissions(bin + "/ffmpeg", std::filesystem::perms::owner_all);
  const std::string log = dir.file("ffmpeg.log"), frames = dir.file("my 'frames'");
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin";
  ::setenv("PATH", (bin + ":" + path).c_str(), 1);
  ::setenv("FAKE_FFMPEG_LOG", log.c_str(), 1);
  const auto r = run({kPhaView, "--model", mesh, "--frames", frames, "--fps", "10", "--from", "0.2", "--to", "0.4",
                      "--size", "160x120"});
  ::setenv("PATH", path.c_str(), 1);
  ::unsetenv("FAKE_FFMPEG_LOG");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readText(frames + "/animation.mp4"), "video\n");
  EXPECT_NE(r.out.find("wrote " + frames + "/animation.mp4"), std::string::npos) << r.out;
  EXPECT_EQ(readText(log), "-loglevel\nerror\n-y\n-framerate\n10\n-i\n" + frames +
                               "/frame_%05d.png\n-pix_fmt\nyuv420p\n-vf\npad=ceil(iw/2)*2:ceil(ih/2)*2\n" + frames +
                               "/.animation.tmp.mp4\n");
  EXPECT_FALSE(fileExists(frames + "/.animation.tmp.mp4"));
}

TEST(PhaViewCli, ExitStatuses) {
  TempDir dir;
  EXPECT_EQ(run({kPhaView, "--bogus"}).exitCode, 2);
  EXPECT_EQ(run({kPhaView, "--help"}).exitCode, 0);
  EXPECT_EQ(run({kPhaView, "--version"}).exitCode, 0);
  EXPECT_EQ(run({kPhaView, "--offscreen", "--screenshot", dir.file("x.png")}).exitCode, 2);  // no model
  EXPECT_EQ(
      run({kPhaView, "--model", dir.file("none.mesh.xml"), "--offscreen", "--screenshot", dir.file("x.png")}).exitCode,
      2);
  requireDisplay();
  const std::string mesh = writeMannequin(dir.path());
  EXPECT_EQ(run({kPhaView, dir.file("missing.pha"), "--model", mesh, "--offscreen", "--screenshot", dir.file("x.png")})
                .exitCode,
            2);
  writeText(dir.file("Bad.pha"),
            "<pha tickLength=\"1\">\n  <procedure name=\"main\">\n    <call name=\"nowhere\" "
            "duration=\"1\"/>\n  </procedure>\n</pha>\n");
  const auto bad =
      run({kPhaView, dir.file("Bad.pha"), "--model", mesh, "--offscreen", "--screenshot", dir.file("x.png")});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("Bad.pha:3:"), std::string::npos) << bad.err;
  EXPECT_FALSE(fileExists(dir.file("x.png")));
}

TEST(PhaViewCli, BenchSkinsOnTheGpuUnlessToldCpu) {
  requireDisplay();
  for (const char* mode : {"gpu", "cpu"}) {
    const auto r = run({kPhaView, "--bench", "--bench-frames", "3", "--size", "160x120", "--skinning", mode});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string want =
        std::string(mode) == "gpu" ? "skinning: 3 on the GPU, 0 on the CPU" : "skinning: 0 on the GPU, 3 on the CPU";
    EXPECT_NE(r.out.find(want), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("| whole frame"), std::string::npos) << r.out;
  }
}

TEST(PhaViewCli, OneLowLevelClip) {
  requireDisplay();
  TempDir dir;
  const std::string mesh = writeMannequin(dir.path());
  const auto ok = run({kPhaView, "--model", mesh, "--clip", "walk", "--offscreen", "--time", "0.5", "--screenshot",
                       dir.file("a.png"), "--size", "160x120"});
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  // a dotted name is module.clip under the root (R4.4): ROOT/lib/Gait.skeleton.xml, clip walk
  std::filesystem::create_directories(dir.file("lib"));
  std::filesystem::copy_file(dir.file("mannequin.skeleton.xml"), dir.file("lib/Gait.skeleton.xml"));
  const auto dotted = run({kPhaView, "--model", mesh, "--root", dir.path(), "--clip", "lib.Gait.walk", "--offscreen",
                           "--screenshot", dir.file("b.png"), "--size", "160x120"});
  EXPECT_EQ(dotted.exitCode, 0) << dotted.err;
  const auto bad = run({kPhaView, "--model", mesh, "--clip", "moonwalk", "--offscreen", "--screenshot",
                        dir.file("c.png"), "--size", "160x120"});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("no animation named 'moonwalk' (it has: walk)"), std::string::npos) << bad.err;
  EXPECT_FALSE(fileExists(dir.file("c.png")));
  // a capture, ROOT/caps/Swing.bvh, retargeted onto the mannequin by bvh2hanim: its one clip is
  // named after the file, and it moves the figure
  hanim::test::TestFigureOptions capture;
  capture.frames = 11;
  std::filesystem::create_directories(dir.file("caps"));
  writeText(dir.file("caps/Swing.bvh"), hanim::test::testFigureBvh(capture));
  for (const char* t : {"0", "0.2"}) {
    const auto swing =
        run({kPhaView, "--model", mesh, "--root", dir.path(), "--clip", "caps.Swing.Swing", "--time", t, "--offscreen",
             "--screenshot", dir.file(std::string("swing") + t + ".png"), "--size", "160x120"});
    EXPECT_EQ(swing.exitCode, 0) << swing.err;
    EXPECT_NE(swing.err.find("retargeted onto the figure's model"), std::string::npos) << swing.err;
  }
  EXPECT_NE(readText(dir.file("swing0.png")), readText(dir.file("swing0.2.png")));
}

TEST(PhaViewCli, TheSourceTreeSampleFindsItsModelAndClipsInTheirX3dForm) {
  if (!fileExists(kWalks)) GTEST_SKIP() << "samples missing";
  requireDisplay();
  TempDir dir;
  // no --model: the nearest pha.config.xml names Mira.mesh; in the source tree its resource folder
  // holds Mira.x3d, converted on the fly (as the clip files are)
  const auto r =
      run({kPhaView, kWalks, "--offscreen", "--time", "2", "--screenshot", dir.file("w.png"), "--size", "160x120"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_GT(distinctColours(dir.file("w.png")), 50u);
  // --clip module.clip converts ROOT/feet_movements1/Steps.x3d like `pha` does
  const std::string root = std::string(HANIM_SOURCE_DIR) + "/samples/programs";
  const auto c = run({kPhaView, "--root", root, "--clip", "feet_movements1.Steps.left_step", "--model",
                      std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/Tomas.x3d", "--offscreen", "--screenshot",
                      dir.file("c.png"), "--size", "160x120"});
  EXPECT_EQ(c.exitCode, 0) << c.err;
  EXPECT_TRUE(fileExists(dir.file("c.png")));
}

// Mask of the figure: pixels that change when it is hidden.
std::vector<uint8_t> maskOf(Viewer& v, size_t i) {
  const Image a = v.capture();
  v.figure(i).setVisible(false);
  const Image b = v.capture();
  v.figure(i).setVisible(true);
  std::vector<uint8_t> m(a.rgb.size() / 3, 0);
  for (size_t k = 0; k < m.size(); ++k)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(a.rgb[3 * k + size_t(c)]) - int(b.rgb[3 * k + size_t(c)])) > 24) m[k] = 1;
  return m;
}

// A display that cannot be used is one [view.display] error and exit status 2 (docs/viewer.md
// "Display problems"), never a signal: a display with no server, no DISPLAY for the window, and
// an X server that goes away while the window is open (Xlib's I/O error handler).
TEST(PhaViewCli, BadDisplayIsAClearErrorNotACrash) {
  if (!fileExists(kWalks)) GTEST_SKIP() << "samples missing";
  TempDir dir;
  const std::string mesh = writeMannequin(dir.path());
  const std::vector<std::string> base = {kPhaView, kWalks, "--model", mesh, "--size", "160x120"};
  auto with = [&](std::vector<std::string> front, std::vector<std::string> extra) {
    for (const std::string& a : base) front.push_back(a);
    for (const std::string& a : extra) front.push_back(a);
    return run(front);
  };
  for (const auto& extra :
       {std::vector<std::string>{}, std::vector<std::string>{"--offscreen", "--screenshot", dir.file("p.png")}}) {
    const auto r = with({"env", "DISPLAY=:98765"}, extra);  // no server has that number
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("pha-view: error: cannot open the X display ':98765'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("[view.display]"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fileExists(dir.file("p.png")));
  const auto unset = with({"env", "-u", "DISPLAY"}, {});
  EXPECT_EQ(unset.exitCode, 2) << unset.err;
  EXPECT_NE(unset.err.find("no X display (DISPLAY is not set); use --offscreen"), std::string::npos) << unset.err;
  // The X server stops while the window is open.
  if (run({"sh", "-c", "command -v Xvfb"}).exitCode != 0) GTEST_SKIP() << "Xvfb missing";
  std::string script =
      "fd=$(mktemp); Xvfb -displayfd 3 -nolisten tcp -screen 0 320x240x24 3>\"$fd\" 2>/dev/null & X=$!\n"
      "for i in $(seq 100); do [ -s \"$fd\" ] && break; sleep 0.1; done\n"
      "DISPLAY=:$(cat \"$fd\") \"$@\" & P=$!\n"
      "sleep 3; kill $X; wait $X 2>/dev/null; wait $P; s=$?; rm -f \"$fd\"; exit $s\n";
  std::vector<std::string> argv = {"bash", "-c", script, "xio"};
  for (const std::string& a : base) argv.push_back(a);
  const auto lost = run(argv);
  EXPECT_EQ(lost.exitCode, 2) << lost.err;
  EXPECT_NE(lost.err.find("error: lost the connection to the X display"), std::string::npos) << lost.err;
  EXPECT_NE(lost.err.find("[view.display]"), std::string::npos) << lost.err;
}

TEST(PhaViewCorpus, ConvertedJinPlaysTheSampleWalk) {
  const std::string jin = hanim::test::corpusFile("x3d/JinLOA4.x3d");
  const std::string x3d2ogre = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
  if (jin.empty() || !fileExists(x3d2ogre) || !fileExists(kWalks))
    GTEST_SKIP() << "corpus, converter or samples missing";
  requireDisplay();
  TempDir dir;
  const auto conv = run({x3d2ogre, jin, "-o", dir.path()});
  ASSERT_EQ(conv.exitCode, 0) << conv.err;
  auto v = smallViewer({dir.file("JinLOA4.mesh.xml")});
  const std::string root = std::string(HANIM_SOURCE_DIR) + "/samples/programs";
  v->setSourceFactory([&](const Figure& f, const PlaySettings& s) {
    return programSource({kWalks, root, "main"}, f, s);
  });
  EXPECT_NEAR(v->clock().length(), 25.68, 1e-6);  // pha-spec §12: 32.1 ticks * 0.8 s
  v->setOverlaysVisible(false);
  v->frameCamera();
  v->clock().seek(2.0);
  const std::vector<uint8_t> a = maskOf(*v, 0);
  const PixelBox want = v->projectedFigureBox();
  v->clock().seek(2.4);  // half a step (0.72 s per step at this point) later
  const std::vector<uint8_t> b = maskOf(*v, 0);
  size_t on = 0, diff = 0;
  for (size_t k = 0; k < a.size(); ++k) on += a[k], diff += a[k] != b[k];
  EXPECT_GT(on, 2000u) << "the figure is not on screen";
  EXPECT_GT(diff, on / 20) << "the figure did not move";
  // the model stays whole: its projection has a humanoid's proportions, taller than wide
  EXPECT_GT(want.y1 - want.y0, 2 * (want.x1 - want.x0) / 3);
  EXPECT_LT(want.y1 - want.y0, 240);
}

}  // namespace
}  // namespace hanim::viewer::test
