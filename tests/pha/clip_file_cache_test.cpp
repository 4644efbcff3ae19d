// Clip files kept from one load to the next (pha/clip_file_cache.h) and the bindings kept with
// them (pha/clip_cache.h): what an editor relies on to re-link on every edit without reading and
// binding every clip again.
#include "pha/clip_file_cache.h"
#include "pha/blender.h"
#include "pha/clip_cache.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::pha::test;

namespace {

const std::string kMain = module(
    "<load src=\"c.Swings\"/>\n<procedure name=\"main\"><call name=\"c.Swings.a\" duration=\"1\"/>"
    "<call name=\"c.Swings.b\" duration=\"1\"/></procedure>");

Program loadWith(const std::string& entry, const RootFiles* files, ClipFileCache* cache, Diagnostics& d) {
  LoadOptions lo;
  lo.files = files;
  lo.clipCache = cache;
  return loadProgram(entry, lo, d);
}

}  // namespace

TEST(ClipFileCache, AnUnchangedClipFileIsNotReadAgainAndAChangedOneIs) {
  Root r;
  r.write("Main.pha", kMain);
  r.writeClips("c/Swings.skeleton.xml", {swingClip("a", 1.0f, "l_hip", 30.0f), swingClip("b", 2.0f, "r_hip", 20.0f)});
  ClipFileCache cache;
  Diagnostics d;
  const Program first = loadWith(r.path() + "/Main.pha", nullptr, &cache, d);
  ASSERT_FALSE(d.hasErrors()) << d.format();
  ASSERT_EQ(first.clipFiles.size(), 1u);
  ASSERT_TRUE(first.clipFiles[0].data);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_EQ(cache.misses(), 1u);

  const Program second = loadWith(r.path() + "/Main.pha", nullptr, &cache, d);
  EXPECT_EQ(second.clipFiles[0].data, first.clipFiles[0].data);  // the same object, not a copy
  EXPECT_EQ(cache.hits(), 1u);

  // rewritten with another length for `b` (and so another size): read again
  r.writeClips("c/Swings.skeleton.xml", {swingClip("a", 1.0f, "l_hip", 30.0f), swingClip("b", 3.5f, "r_hip", 20.0f)});
  const Program third = loadWith(r.path() + "/Main.pha", nullptr, &cache, d);
  ASSERT_FALSE(d.hasErrors()) << d.format();
  EXPECT_NE(third.clipFiles[0].data, first.clipFiles[0].data);
  ASSERT_EQ(third.clipFiles[0].data->clips.size(), 2u);
  EXPECT_FLOAT_EQ(third.clipFiles[0].data->clips[1].length, 3.5f);
  EXPECT_EQ(cache.misses(), 2u);
  EXPECT_EQ(cache.size(), 1u);  // the old version is replaced, not kept beside
}

TEST(ClipFileCache, FilesInMemoryAreReadAgainAfterEveryAdd) {
  MemoryFiles mem;
  mem.add("/r/Main.pha", kMain);
  mem.add("/r/c/Swings.skeleton.xml", writeSkeletonXml(legSkeleton(), {swingClip("a", 1.0f, "l_hip", 30.0f),
                                                                       swingClip("b", 2.0f, "r_hip", 20.0f)}));
  ClipFileCache cache;
  Diagnostics d;
  const Program one = loadWith("/r/Main.pha", &mem, &cache, d);
  const Program two = loadWith("/r/Main.pha", &mem, &cache, d);
  ASSERT_FALSE(d.hasErrors()) << d.format();
  EXPECT_EQ(one.clipFiles[0].data, two.clipFiles[0].data);
  // the same text added again is a new version: read again (a MemoryFiles cannot tell)
  mem.add("/r/c/Swings.skeleton.xml", writeSkeletonXml(legSkeleton(), {swingClip("a", 1.0f, "l_hip", 30.0f),
                                                                       swingClip("b", 2.0f, "r_hip", 20.0f)}));
  const Program three = loadWith("/r/Main.pha", &mem, &cache, d);
  EXPECT_NE(three.clipFiles[0].data, one.clipFiles[0].data);
  EXPECT_EQ(cache.hits(), 1u);
  EXPECT_EQ(cache.misses(), 2u);
}

TEST(ClipFileCache, AFileThatCannotBeReadIsNotKeptAndIsReportedEveryTime) {
  Root r;
  r.write("Main.pha", kMain);
  r.write("c/Swings.skeleton.xml", "<skeleton>");  // not well-formed
  ClipFileCache cache;
  for (int i = 0; i < 2; ++i) {
    Diagnostics d;
    const Program p = loadWith(r.path() + "/Main.pha", nullptr, &cache, d);
    EXPECT_NE(d.format().find("cannot be used"), std::string::npos) << d.format();
    EXPECT_FALSE(p.clipFiles[0].data);
  }
  EXPECT_EQ(cache.size(), 0u);
}

TEST(BoundClipCache, BindingsOfClipFilesNoLongerUsedAreDropped) {
  Root r;
  r.write("Main.pha", kMain);
  r.writeClips("c/Swings.skeleton.xml", {swingClip("a", 1.0f, "l_hip", 30.0f), swingClip("b", 2.0f, "r_hip", 20.0f)});
  ClipFileCache files;
  BlendSettings bs;
  bs.clipCache = std::make_shared<BoundClipCache>(legSkeleton());
  Diagnostics d;
  auto tl = link(loadWith(r.path() + "/Main.pha", nullptr, &files, d), {}, d);
  ASSERT_TRUE(tl) << d.format();
  auto blender = std::make_unique<Blender>(*tl, legSkeleton(), bs);
  EXPECT_EQ(bs.clipCache->size(), 2u);
  // linked again: the same clips, no new bindings
  auto again = link(loadWith(r.path() + "/Main.pha", nullptr, &files, d), {}, d);
  Blender second(*again, legSkeleton(), bs);
  EXPECT_EQ(bs.clipCache->size(), 2u);
  EXPECT_EQ(bs.clipCache->dropUnused(), 0u);  // still used by both timelines and the file cache

  // the clip file changes; the new program binds its two clips
  r.writeClips("c/Swings.skeleton.xml", {swingClip("a", 1.5f, "l_hip", 30.0f), swingClip("b", 2.0f, "r_hip", 20.0f)});
  auto edited = link(loadWith(r.path() + "/Main.pha", nullptr, &files, d), {}, d);
  ASSERT_TRUE(edited) << d.format();
  Blender third(*edited, legSkeleton(), bs);
  EXPECT_EQ(bs.clipCache->size(), 4u);
  EXPECT_EQ(bs.clipCache->dropUnused(), 0u);  // the old file is still held by the old timelines
  blender.reset();
  second = Blender(*edited, legSkeleton(), bs);
  tl.reset();
  again.reset();
  EXPECT_EQ(bs.clipCache->dropUnused(), 2u);  // only the cache held the old file
  EXPECT_EQ(bs.clipCache->size(), 2u);
  EXPECT_NEAR(third.duration(), 2.0, 1e-9);
}
