// Generated worst cases for the PHA tools: parse + load + link time grows linearly with
// the number of calls, parallel branches and modules (growth ratio n -> 8n, tests/support/growth.h),
// measured on an in-memory ROOT (pha/root_files.h) so that the disk does not add noise.
#include "core/ogre_xml.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "pha/root_files.h"
#include "tests/pha/support/pha_fixture.h"
#include "tests/support/growth.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::pha;
using namespace hanim::pha::test;
using hanim::test::growthRatio;
using hanim::test::kLinearGrowthBound;

namespace {

const std::string& clipFile() {
  static const std::string text =
      writeSkeletonXml(legSkeleton(), {swingClip("a", 1.0f, "l_hip", 10), swingClip("b", 1.0f, "r_hip", 20)});
  return text;
}

// Loads /r/Main.pha from `mem` and links it; expects `instances` clip instances.
void loadAndLink(MemoryFiles& mem, size_t instances) {
  mem.add("/r/c/Clips.skeleton.xml", clipFile());
  LoadOptions lo;
  lo.root = "/r";
  lo.files = &mem;
  Diagnostics d;
  const Program p = loadProgram("/r/Main.pha", lo, d);
  LinkOptions o;
  o.limits.maxDepth = 100'000;
  const auto tl = link(p, o, d);
  ASSERT_TRUE(tl) << d.format().substr(0, 1000);
  ASSERT_EQ(tl->instances.size(), instances);
}

void manyCalls(int n) {
  std::string body;
  for (int i = 0; i < n; ++i) body += std::string("<call name=\"") + (i % 2 ? "a" : "b") + "\" duration=\"1\"/>\n";
  MemoryFiles mem;
  mem.add("/r/Main.pha", module("<load src=\"c.Clips\"/>\n<procedure name=\"main\">\n" + body + "</procedure>"));
  loadAndLink(mem, size_t(n));
}

void manyBranches(int n) {
  std::string branches;
  for (int i = 0; i < n; ++i)
    branches +=
        "<sequence joints=\"l_hip\"><call name=\"a\" duration=\"1\"/><call name=\"b\" duration=\"2\"/></sequence>\n";
  MemoryFiles mem;
  mem.add("/r/Main.pha", module("<load src=\"c.Clips\"/>\n<procedure name=\"main\">\n<parallel>\n" + branches +
                                "</parallel>\n<call name=\"a\" duration=\"1\"/>\n</procedure>"));
  loadAndLink(mem, size_t(2 * n + 1));
}

// Main includes M0, each M_i includes M_{i+1}; s_i calls s_{i+1}, the last calls clip a twice:
// n modules read, procedures nested n + 1 deep, 2 clip instances.
void includeChain(int n) {
  MemoryFiles mem;
  for (int i = 0; i < n; ++i) {
    const bool last = i + 1 == n;
    const std::string next = last ? "<load src=\"c.Clips\"/>" : "<include src=\"m.M" + std::to_string(i + 1) + "\"/>";
    const std::string call = last ? "<call name=\"a\" duration=\"1\" repeat=\"2\"/>"
                                  : "<call name=\"s" + std::to_string(i + 1) + "\" duration=\"1\"/>";
    mem.add("/r/m/M" + std::to_string(i) + ".pha",
            module(next + "<procedure name=\"s" + std::to_string(i) + "\">" + call + "</procedure>"));
  }
  mem.add("/r/Main.pha",
          module("<include src=\"m.M0\"/>\n<procedure name=\"main\"><call name=\"s0\" duration=\"4\"/></procedure>"));
  loadAndLink(mem, 2);
}

}  // namespace

TEST(PhaWorstCase, AProcedureWithManyCallsLinksInLinearTime) {
  const double g = growthRatio(manyCalls, 1000);
  EXPECT_LT(g, kLinearGrowthBound);
  std::printf("growth n -> 8n: %.1f\n", g);
}

TEST(PhaWorstCase, AParallelWithManyBranchesLinksInLinearTime) {
  const double g = growthRatio(manyBranches, 300);
  EXPECT_LT(g, kLinearGrowthBound);
  std::printf("growth n -> 8n: %.1f\n", g);
}

TEST(PhaWorstCase, ALongIncludeChainLoadsInLinearTime) {
  const double g = growthRatio(includeChain, 150);
  EXPECT_LT(g, kLinearGrowthBound);
  std::printf("growth n -> 8n: %.1f\n", g);
}
