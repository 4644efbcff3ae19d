// The worked examples of docs/pha-language.md §10 (pha-spec §10): every program under
// tests/pha/programs/lang2/guide/ is linked on a copy of samples/programs/ and must give the clip
// sequence its first comment states — worked out by hand in the guide, not by this linker — or
// fail with the rule and line it states.
#include "pha/cli/program.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

using namespace hanim;
using namespace hanim::pha;
namespace fs = std::filesystem;

namespace {

struct Expected {
  std::string clip;
  double start = 0, ticks = 0;
};

std::string comment(const std::string& text, const std::string& key) {
  const std::string open = "<!-- " + key + ":";
  const size_t a = text.find(open);
  if (a == std::string::npos) return {};
  const size_t b = text.find("-->", a);
  return text.substr(a + open.size(), b - a - open.size());
}

std::vector<Expected> expectedClips(const std::string& spec) {
  std::vector<Expected> r;
  std::stringstream ss(spec);
  std::string item;
  static const std::regex one(R"(\s*(\S+)\s+start=(\S+)\s+ticks=(\S+)\s*)");
  while (std::getline(ss, item, ';')) {
    std::smatch m;
    if (!std::regex_match(item, m, one)) {
      ADD_FAILURE() << "cannot read the expectation '" << item << "'";
      continue;
    }
    r.push_back(Expected{m[1], std::stod(m[2]), std::stod(m[3])});
  }
  return r;
}

class GuidePrograms : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy(std::string(HANIM_SOURCE_DIR) + "/samples/programs", root_.path(), fs::copy_options::recursive);
    fs::copy(std::string(HANIM_SOURCE_DIR) + "/tests/pha/programs/lang2/guide", root_.path() + "/guide",
             fs::copy_options::recursive);
  }
  hanim::test::TempDir root_;
};

}  // namespace

TEST_F(GuidePrograms, EveryWorkedExampleGivesTheTimelineWorkedOutByHandR10) {
  size_t checked = 0;
  for (const auto& entry : fs::directory_iterator(root_.path() + "/guide")) {
    if (entry.path().extension() != ".pha") continue;
    const std::string text = hanim::test::readText(entry.path().string());
    const std::string name = entry.path().filename().string();
    const std::string clips = comment(text, "expect"), failure = comment(text, "expect-error");
    if (clips.empty() && failure.empty()) continue;  // a base module linked through its derived one
    LinkOptions options;
    std::stringstream args(comment(text, "args"));
    for (std::string a; args >> a;) options.arguments.emplace_back(a.substr(0, a.find('=')), a.substr(a.find('=') + 1));
    LoadOptions lo;
    lo.root = root_.path();
    lo.x3dClips = pha::cli::x3dClipLoader();
    Diagnostics d;
    std::optional<Timeline> tl;
    {
      Program p = loadProgram(entry.path().string(), lo, d);
      tl = link(p, options, d);
    }
    ++checked;
    if (!failure.empty()) {
      std::smatch m;
      const std::string f = failure;
      ASSERT_TRUE(std::regex_search(f, m, std::regex(R"((\S+)\s+line=(\d+))"))) << name;
      EXPECT_FALSE(tl) << name;
      bool found = false;
      for (const Diagnostic& x : d.items)
        found = found || (x.severity == Severity::Error && x.rule == m[1].str() && x.line == std::stoi(m[2]));
      EXPECT_TRUE(found) << name << ": expected " << failure << "\n" << d.format();
      continue;
    }
    ASSERT_TRUE(tl) << name << "\n" << d.format();
    const std::vector<Expected> want = expectedClips(clips);
    ASSERT_EQ(tl->instances.size(), want.size()) << name;
    for (size_t i = 0; i < want.size(); ++i) {
      const ClipInstance& in = tl->instances[i];
      EXPECT_EQ(tl->refOf(in).name, want[i].clip) << name << " clip " << i;
      EXPECT_NEAR(in.start / tl->tickLength, want[i].start, 1e-9) << name << " clip " << i;
      EXPECT_NEAR(in.ticks, want[i].ticks, 1e-9) << name << " clip " << i;
    }
  }
  EXPECT_GE(checked, 11u);
}
