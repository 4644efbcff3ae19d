// A gzip bomb — 4 MiB of gzip that would inflate to 4 GiB of zeros, 64 gzip members of 64 MiB each
// one after the other, as `cat` makes them — given to every tool that reads X3D: x3d2ogre,
// hanim-validate --fix and pha bake (as a clip file of the program). Each refuses it with the input
// limit's error (the file, rule "limit"), writes nothing and leaves the input as it was. The inflated
// size is counted before anything is kept (converters/x3d/scene_input.h), so no tool holds any of the
// expansion (their largest resident size is measured against the limit, 512 MiB: XmlLimits in
// core/xml_document.h).
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>

#include <cstdio>

#include <sys/resource.h>

namespace hanim::pha::test {
namespace {

using hanim::test::fileExists;
using hanim::test::listDir;
using hanim::test::readText;
using hanim::test::run;
using hanim::test::RunResult;
using hanim::test::TempDir;
using hanim::test::writeText;

const std::string kBin = HANIM_BINARY_DIR;
const std::string kX3d2ogre = kBin + "/converters/x3d2ogre";
const std::string kValidate = kBin + "/converters/hanim-validate";
const std::string kTomas = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/Tomas.x3d";

constexpr uint64_t kMember = 64ull << 20;  // inflated bytes per gzip member
constexpr int kMembers = 64;               // 4 GiB in all
const std::string kLimitMessage =
    "error: gzip content is larger than the limit of 536870912 bytes once inflated (refused while inflating) "
    "[limit]";

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// The largest resident size of the children waited for so far, in KiB.
long childrenMaxRssKiB() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_maxrss;
}

}  // namespace

TEST(GzipBomb, EveryToolRefusesItAtTheInputLimitAndWritesNothing) {
  if (!fileExists(kX3d2ogre) || !fileExists(kValidate) || !fileExists(phaBinary()))
    GTEST_SKIP() << "the tools are not built";
  // getrusage reports the largest child waited for in this process's whole life: when an earlier
  // test of the same process already ran a larger child (running the test binary whole, not one
  // test per process as ctest does), the figure below says nothing about these tools.
  const long before = childrenMaxRssKiB();
  TempDir dir;
  const std::string member = hanim::test::gzipZeros(kMember);
  std::string bomb;
  for (int i = 0; i < kMembers; ++i) bomb += member;
  ASSERT_LT(bomb.size(), 5u << 20);  // 4 GiB of zeros in under 5 MiB of gzip
  const std::string x3dz = dir.file("bomb.x3d.gz"), wrlz = dir.file("bomb.wrl.gz");
  writeText(x3dz, bomb);
  writeText(wrlz, bomb);

  // x3d2ogre: the error names the file; nothing is written (its output folder is made first, as
  // architecture.md's output policy says, and stays empty).
  const RunResult conv = run({kX3d2ogre, x3dz, "-o", dir.file("out")});
  EXPECT_EQ(conv.exitCode, 1) << conv.err;
  EXPECT_TRUE(contains(conv.err, x3dz + ": " + kLimitMessage)) << conv.err;
  EXPECT_TRUE(listDir(dir.file("out")).empty()) << "x3d2ogre wrote output";

  // hanim-validate --fix: the same error, no fixed file, the input untouched.
  const RunResult val = run({kValidate, wrlz, "--fix", "-o", dir.file("fixed.wrl.gz")});
  EXPECT_EQ(val.exitCode, 1) << val.err << val.out;
  EXPECT_TRUE(contains(val.err, wrlz + ": " + kLimitMessage)) << val.err;
  EXPECT_FALSE(fileExists(dir.file("fixed.wrl.gz")));
  EXPECT_TRUE(readText(wrlz) == bomb) << "hanim-validate changed its input";

  // pha bake: the bomb as the clip file clips/Bomb.x3d.gz of a program. The load is refused where the
  // program names it (rule D4.11), with the limit's error on the clip file as a note; nothing baked.
  Root r;
  r.write("clips/Bomb.x3d.gz", bomb);
  const std::string program = r.write(
      "M.pha",
      module("<load src=\"clips.Bomb\"/>\n<procedure name=\"main\"><call name=\"clips.Bomb.walk\" duration=\"1\"/>"
             "</procedure>"));
  const std::string clipFile = r.path() + "/clips/Bomb.x3d.gz";
  const std::string baked = dir.file("baked/walk.skeleton.xml");
  const RunResult bake = run({phaBinary(), "bake", program, "--model", kTomas, "-o", baked});
  EXPECT_EQ(bake.exitCode, 1) << bake.err;
  // module() puts the <load> on line 3
  EXPECT_TRUE(contains(bake.err, program + ":3:1: error: clip file '" + clipFile +
                                     "' cannot be used: gzip content is larger than the limit of 536870912 bytes "
                                     "once inflated (refused while inflating) [D4.11]"))
      << bake.err;
  EXPECT_TRUE(contains(bake.err, clipFile + ": note: gzip content is larger than the limit of 536870912 bytes once "
                                            "inflated (refused while inflating) [limit]"))
      << bake.err;
  EXPECT_FALSE(fileExists(baked));
  EXPECT_TRUE(listDir(r.path() + "/clips") == std::vector<std::string>{"Bomb.x3d.gz"});

  // Refused before it was expanded: the inflated size is counted first, nothing kept, so no tool
  // held even the 512 MiB of the limit (each runs in well under 256 MiB).
  if (before < 256l * 1024)
    EXPECT_LT(childrenMaxRssKiB(), 256l * 1024) << "a tool held " << childrenMaxRssKiB() / 1024 << " MiB";
  else
    std::printf("an earlier child of this process held %ld MiB: the tools' sizes are not measured here\n",
                before / 1024);
}

}  // namespace hanim::pha::test
