// Replays every kept fuzz finding (tests/fuzz-regressions/<harness>/*) and every committed seed
// (tests/fuzz/seeds/<harness>/*) through its harness. A harness must return normally:
// a crash, a sanitizer report (in the ASan build) or an escaping exception fails the test.
#include "tests/fuzz/harness/harness.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;
using hanim::fuzz::harnesses;

namespace {

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> r;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) r.push_back(e.path());
  std::sort(r.begin(), r.end());
  return r;
}

void replay(const hanim::fuzz::Harness& h, const fs::path& dir, size_t& count) {
  for (const fs::path& p : filesIn(dir)) {
    SCOPED_TRACE(p.string());
    // A crash ends the process before gtest can print the trace: name the input first.
    if (std::getenv("HANIM_REPLAY_VERBOSE")) std::fprintf(stderr, "replay %s: %s\n", h.name, p.c_str());
    const std::string bytes = hanim::test::readText(p.string());
    EXPECT_NO_THROW(h.run(bytes));
    ++count;
  }
}

const fs::path source = HANIM_SOURCE_DIR;

}  // namespace

TEST(FuzzReplay, EveryRegressionFolderNamesAHarness) {
  // A typo in a folder name would silently stop its inputs from being replayed.
  for (const auto& e : fs::directory_iterator(source / "tests/fuzz-regressions")) {
    if (!e.is_directory()) continue;
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(std::any_of(harnesses().begin(), harnesses().end(), [&](const auto& h) { return name == h.name; }))
        << name;
  }
}

TEST(FuzzReplay, KeptFindingsAndSeedsRunCleanly) {
  size_t findings = 0, seeds = 0;
  for (const auto& h : harnesses()) {
    replay(h, source / "tests/fuzz-regressions" / h.name, findings);
    replay(h, source / "tests/fuzz/seeds" / h.name, seeds);
  }
  EXPECT_GT(findings, 0u);
  EXPECT_GT(seeds, 0u);
}

TEST(FuzzReplay, PhaBundlesSplitIntoFiles) {
  const auto files = hanim::fuzz::phaBundle("<pha/>\n==> m/Lib.pha\n<pha a=\"1\"/>\n==> ../Out.pha\nx");
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].path, "Main.pha");
  EXPECT_EQ(files[0].text, "<pha/>");
  EXPECT_EQ(files[1].path, "m/Lib.pha");
  EXPECT_EQ(files[1].text, "<pha a=\"1\"/>");
  EXPECT_EQ(files[2].path, "../Out.pha");
  EXPECT_EQ(files[2].text, "x");
  EXPECT_EQ(hanim::fuzz::phaBundle("only").size(), 1u);
}
