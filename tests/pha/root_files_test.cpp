// Where the loader reads ROOT from (pha/root_files.h): the file system or memory. The same program
// must load and link to the same timeline either way (R4.4/R4.5, R5.1/R5.2, D4.5, D4.9).
#include "pha/root_files.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "pha/timeline_format.h"
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::pha::test;
namespace fs = std::filesystem;

namespace {

// Every regular file under `dir`, added to `mem` under `prefix` + its path relative to `dir`.
void copyTree(const std::string& dir, const std::string& prefix, MemoryFiles& mem) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      mem.add(prefix + "/" + fs::relative(e.path(), dir).string(), hanim::test::readText(e.path().string()));
}

// The timeline JSON with the ROOT prefix of every path removed, so disk and memory compare.
std::string withoutRoot(std::string json, const std::string& root) {
  for (size_t at; (at = json.find(root)) != std::string::npos;) json.erase(at, root.size());
  return json;
}

}  // namespace

TEST(MemoryFiles, NormalisesPathsLexically) {
  EXPECT_EQ(MemoryFiles::normalise("a/./b/../c"), "/a/c");
  EXPECT_EQ(MemoryFiles::normalise("/../../x//y/"), "/x/y");  // `..` above "/" stays at "/"
  EXPECT_EQ(MemoryFiles::normalise(""), "/");
  MemoryFiles m;
  m.add("/r/m/Lib.pha", "x");
  EXPECT_EQ(m.kind("/r/m/Lib.pha"), RootFiles::Kind::File);
  EXPECT_EQ(m.kind("/r/m"), RootFiles::Kind::Folder);
  EXPECT_EQ(m.kind("/r/m/"), RootFiles::Kind::Folder);
  EXPECT_EQ(m.kind("/r/m/L"), RootFiles::Kind::Missing);  // a prefix of a file name is not a folder
  EXPECT_EQ(m.kind("/r/mx"), RootFiles::Kind::Missing);
  EXPECT_EQ(m.canonical("/r/x/../m/Lib.pha"), "/r/m/Lib.pha");
  EXPECT_EQ(m.canonical("/r/nothing"), "");
  EXPECT_EQ(m.read("/r/m/Lib.pha", 1), "x");
  try {
    m.read("/r/m/Lib.pha", 0);
    FAIL() << "a file over the size limit was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.rule, "limit");
  }
  EXPECT_THROW(m.read("/r/none.pha", 100), InputError);
}

TEST(MemoryFiles, TheSection12ExampleLinksTheSameFromMemoryAsFromDisk) {
  Root r;
  r.installSamples();
  Diagnostics onDisk;
  const auto fromDisk = r.link("Walks.pha", onDisk);
  ASSERT_TRUE(fromDisk) << onDisk.format();

  MemoryFiles mem;
  copyTree(r.path(), "/mem/programs", mem);
  LoadOptions lo;
  lo.root = "/mem/programs";
  lo.files = &mem;
  Diagnostics inMemory;
  const Program p = loadProgram("/mem/programs/Walks.pha", lo, inMemory);
  const auto fromMemory = link(p, {}, inMemory);
  ASSERT_TRUE(fromMemory) << inMemory.format();
  EXPECT_EQ(p.modules.size(), 3u);  // Walks, basic_movements.Turns, More_Turns
  // 32.1 ticks (pha-spec §12) and identical instances, transitions, paths and call sites.
  EXPECT_DOUBLE_EQ(fromMemory->ticks, 32.1);
  EXPECT_EQ(withoutRoot(timelineJson(*fromMemory), "/mem/programs/"),
            withoutRoot(timelineJson(*fromDisk), r.path() + "/"));
}

TEST(MemoryFiles, MissingModulesAndClipFilesAreReportedAsOnDiskR4_4_R4_5) {
  MemoryFiles mem;
  mem.add("/r/Main.pha", module("<include src=\"m.Gone\"/>\n<include src=\"m.Bad\"/>\n<load src=\"c.Gone\"/>\n"
                                "<procedure name=\"main\"><call name=\"x\" duration=\"1\"/></procedure>"));
  mem.add("/r/m/Bad.pha", "<pha tickLength=");  // present but not XML
  LoadOptions lo;
  lo.files = &mem;
  Diagnostics d;
  const Program p = loadProgram("/r/Main.pha", lo, d);
  const std::string text = d.format();
  EXPECT_NE(text.find("/r/Main.pha:3:1: error: module 'm.Gone' not found: there is no file '/r/m/Gone.pha'"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("clip file 'c.Gone' not found"), std::string::npos) << text;
  EXPECT_NE(text.find("/r/Main.pha:5:1: error: clip file 'c.Gone' not found"), std::string::npos) << text;
  // a module that is there but not XML: its own error, and a note at the include (D4.11)
  EXPECT_NE(text.find("/r/m/Bad.pha:1:"), std::string::npos) << text;
  EXPECT_NE(text.find("/r/Main.pha:4:1: note: '/r/m/Bad.pha' (included here) is not a valid PHA module"),
            std::string::npos)
      << text;
  EXPECT_EQ(p.modules.size(), 2u);
  // an entry that is not there is unreadable input (exit 2), as on disk
  EXPECT_THROW(loadProgram("/r/None.pha", lo, d), UnreadableInput);
  // ROOT must be a folder
  lo.root = "/r/Main.pha";
  EXPECT_THROW(loadProgram("/r/Main.pha", lo, d), UnreadableInput);
}

TEST(OverlayFiles, AReplacedTextIsReadInsteadOfTheFileOnDiskWhichStaysUntouched) {
  Root r;
  r.installSamples();
  const std::string walks = r.path() + "/Walks.pha";
  const std::string onDisk = hanim::test::readText(walks);
  OverlayFiles over;
  EXPECT_EQ(over.read(walks, 1 << 20), onDisk);  // nothing replaced: the disk
  EXPECT_EQ(over.version(walks), diskFiles().version(walks));
  EXPECT_FALSE(diskFiles().version(walks).empty());

  // main plays one normal_walk of 2 ticks: 2 ticks x 0.8 s
  std::string edited = onDisk;
  const size_t from = edited.find("<procedure name=\"main\">");
  const size_t to = edited.find("</procedure>", from);
  ASSERT_NE(to, std::string::npos);
  edited.replace(from, to - from, "<procedure name=\"main\">\n    <call name=\"normal_walk\" duration=\"2\"/>\n  ");
  over.set(r.path() + "/./Walks.pha", edited);  // the same file by another spelling
  EXPECT_TRUE(over.replaced(walks));
  EXPECT_EQ(over.read(walks, 1 << 20), edited);
  EXPECT_EQ(over.kind(walks), RootFiles::Kind::File);
  EXPECT_EQ(over.canonical(walks), diskFiles().canonical(walks));
  EXPECT_NE(over.version(walks), diskFiles().version(walks));
  const std::string v1 = over.version(walks);
  over.set(walks, edited);
  EXPECT_NE(over.version(walks), v1);  // every replacement is a new version

  LoadOptions lo;
  lo.files = &over;
  Diagnostics d;
  const Program p = loadProgram(walks, lo, d);
  const auto tl = link(p, {}, d);
  ASSERT_TRUE(tl) << d.format();
  EXPECT_DOUBLE_EQ(tl->ticks, 2.0);
  EXPECT_NEAR(tl->seconds, 1.6, 1e-9);
  EXPECT_EQ(hanim::test::readText(walks), onDisk);  // the disk is untouched

  // the modules it includes are still read from disk
  EXPECT_EQ(p.modules.size(), 3u);
  EXPECT_TRUE(over.restore(walks));
  EXPECT_FALSE(over.restore(walks));
  EXPECT_EQ(over.read(walks, 1 << 20), onDisk);
}

TEST(OverlayFiles, ADocumentNotOnDiskCanBeLoadedAndIncluded) {
  Root r;
  r.installSamples();
  OverlayFiles over;
  // a new module beside the sample ones, and a new entry that includes it
  over.set(r.path() + "/basic_movements/Mine.pha",
           module("<load src=\"feet_movements1.Steps\"/>\n<procedure name=\"twice\">"
                  "<call name=\"feet_movements1.Steps.left_step\" duration=\"1\"/>"
                  "<call name=\"feet_movements1.Steps.right_step\" duration=\"1\"/></procedure>"));
  over.set(r.path() + "/New.pha", module("<include src=\"basic_movements.Mine\"/>\n<procedure name=\"main\">"
                                         "<call name=\"twice\" duration=\"3\"/></procedure>",
                                         0.5));
  EXPECT_EQ(over.size(), 2u);
  EXPECT_EQ(diskFiles().kind(r.path() + "/New.pha"), RootFiles::Kind::Missing);
  EXPECT_EQ(over.kind(r.path() + "/New.pha"), RootFiles::Kind::File);
  EXPECT_TRUE(over.readable(r.path() + "/basic_movements/Mine.pha"));
  EXPECT_EQ(over.canonical(r.path() + "/basic_movements/../New.pha"), diskFiles().canonical(r.path()) + "/New.pha");
  EXPECT_EQ(over.canonical(r.path() + "/Nothing.pha"), "");
  // a folder that does not exist is refused
  EXPECT_THROW(over.set(r.path() + "/drafts/Mine.pha", "x"), InputError);
  LoadOptions lo;
  lo.files = &over;
  Diagnostics d;
  const Program p = loadProgram(r.path() + "/New.pha", lo, d);
  const auto tl = link(p, {}, d);
  ASSERT_TRUE(tl) << d.format();
  EXPECT_EQ(tl->instances.size(), 2u);
  EXPECT_NEAR(tl->seconds, 1.5, 1e-9);  // 3 ticks of 0.5 s
  EXPECT_EQ(p.modules[1].dottedName, "basic_movements.Mine");
  EXPECT_FALSE(std::filesystem::exists(r.path() + "/basic_movements/Mine.pha"));
  over.clear();
  EXPECT_EQ(over.kind(r.path() + "/New.pha"), RootFiles::Kind::Missing);
}
