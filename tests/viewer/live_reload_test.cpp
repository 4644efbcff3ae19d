// Live reload: an edit on disk reaches the running viewer without a restart; a broken
// edit keeps the last good program and shows the diagnostic in the HUD.
#include "tests/viewer/viewer_fixture.h"

#include "viewer/clip_source.h"
#include "viewer/pha_source.h"

#include <filesystem>
#include <thread>

namespace hanim::viewer::test {
namespace {

using hanim::test::readText;
using hanim::test::TempDir;
using hanim::test::writeText;

// Rewrites a file so that its mtime surely changes (file systems with coarse timestamps).
void rewrite(const std::string& path, const std::string& text) {
  const auto before = std::filesystem::last_write_time(path);
  writeText(path, text);
  if (std::filesystem::last_write_time(path) == before)
    std::filesystem::last_write_time(path, before + std::chrono::seconds(1));
}

TEST(LiveReload, ClipFileEditChangesTheTimelineAndABrokenEditKeepsTheOldClip) {
  requireDisplay();
  TempDir dir;
  const std::string mesh = writeMannequin(dir.path());
  const std::string clips = dir.file("clips.skeleton.xml");
  Mannequin m = makeMannequin(MannequinDetail::small());
  writeText(clips, writeSkeletonXml(m.skeleton, m.clips));
  auto v = smallViewer({mesh});
  v->setSourceFactory([&](const Figure& f, const PlaySettings& s) -> std::unique_ptr<AnimationSource> {
    auto src = std::make_unique<ClipSource>(loadClipSource(clips, "walk", f.skeleton()));
    src->configure(s);
    return src;
  });
  v->frameCamera();
  EXPECT_DOUBLE_EQ(v->clock().length(), 1.0);
  v->clock().seek(0.6);
  EXPECT_FALSE(v->reloadIfChanged());

  // the walk slowed to 2 s: every key time doubled
  for (Track& t : m.clips[0].tracks)
    for (Key& k : t.keys) k.time *= 2.0f;
  m.clips[0].length = 2.0f;
  rewrite(clips, writeSkeletonXml(m.skeleton, m.clips));
  EXPECT_TRUE(v->reloadIfChanged());
  EXPECT_EQ(v->errorText(), "");
  EXPECT_DOUBLE_EQ(v->clock().length(), 2.0);
  EXPECT_DOUBLE_EQ(v->timeline().length(), 2.0);
  EXPECT_DOUBLE_EQ(v->clock().time(), 0.6);  // keeps playing from the same time

  // a broken edit: the old clip stays, the HUD says why with file and line
  const std::string good = readText(clips);
  rewrite(clips, good.substr(0, good.size() / 2));
  EXPECT_TRUE(v->reloadIfChanged());
  EXPECT_NE(v->errorText().find(clips + ":"), std::string::npos) << v->errorText();
  EXPECT_NE(v->hudText().find("RELOAD FAILED"), std::string::npos);
  EXPECT_DOUBLE_EQ(v->clock().length(), 2.0);
  v->tick(0.1);  // still plays
  EXPECT_NEAR(v->clock().time(), 0.7, 1e-12);

  rewrite(clips, good);
  EXPECT_TRUE(v->reloadIfChanged());
  EXPECT_EQ(v->errorText(), "");
}

TEST(LiveReload, PhaProgramDurationEditRelinksAndASyntaxErrorKeepsTheOldProgram) {
  requireDisplay();
  TempDir dir;
  const std::string mesh = writeMannequin(dir.path());
  std::filesystem::create_directories(dir.file("root/clips"));
  const Mannequin m = makeMannequin(MannequinDetail::small());
  writeText(dir.file("root/clips/Gait.skeleton.xml"), writeSkeletonXml(m.skeleton, m.clips));
  const std::string program = dir.file("root/Walk.pha");
  auto text = [](const char* second) {
    return std::string(
               "<?xml version=\"1.0\"?>\n<pha tickLength=\"0.5\">\n  <load src=\"clips.Gait\"/>\n"
               "  <procedure name=\"main\">\n    <call name=\"walk\" duration=\"2\"/>\n"
               "    <call name=\"walk\" duration=\"") +
           second + "\"/>\n  </procedure>\n</pha>\n";
  };
  writeText(program, text("2"));
  auto v = smallViewer({mesh});
  const std::string root = dir.file("root");
  v->setSourceFactory([&](const Figure& f, const PlaySettings& s) {
    return makePhaSource({program, root, "main"}, f.skeleton(), s);
  });
  // (2 + 2) ticks * 0.5 s (R6.1)
  EXPECT_NEAR(v->clock().length(), 2.0, 1e-9);
  EXPECT_EQ(v->figure(0).source()->timeline().clips.size(), 2u);
  v->clock().seek(1.2);

  rewrite(program, text("4"));  // (2 + 4) * 0.5 = 3 s
  EXPECT_TRUE(v->reloadIfChanged());
  EXPECT_EQ(v->errorText(), "");
  EXPECT_NEAR(v->clock().length(), 3.0, 1e-9);
  EXPECT_NEAR(v->timeline().length(), 3.0, 1e-9);
  const TimelineView tl = v->figure(0).source()->timeline();
  ASSERT_EQ(tl.clips.size(), 2u);
  EXPECT_NEAR(tl.clips[1].end - tl.clips[1].start, 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(v->clock().time(), 1.2);

  std::string broken = text("4");
  broken.replace(broken.find("</procedure>"), 12, "</procedur>");
  rewrite(program, broken);
  EXPECT_TRUE(v->reloadIfChanged());
  EXPECT_NE(v->errorText().find("Walk.pha:"), std::string::npos) << v->errorText();
  EXPECT_NE(v->hudText().find("RELOAD FAILED"), std::string::npos);
  EXPECT_NEAR(v->clock().length(), 3.0, 1e-9);  // the last good program plays on
  const HudInfo info = v->figure(0).source()->info(0.1);
  EXPECT_EQ(info.procedure, "main");
  ASSERT_EQ(info.playing.size(), 1u);
  EXPECT_NE(info.playing[0].clip.find("walk"), std::string::npos);
}

}  // namespace
}  // namespace hanim::viewer::test
