// The real `pha` binary: check and timeline, exit statuses, diagnostics format and the JSON
// contract (architecture.md §4, §5).
#include "core/output_policy.h"
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace hanim;
using namespace hanim::pha::test;
using hanim::test::run;

namespace {
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(Cli, HelpVersionAndUsageErrors) {
  auto r = run({phaBinary(), "--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(contains(r.out, "check")) << r.out;
  EXPECT_TRUE(contains(r.out, "timeline")) << r.out;
  r = run({phaBinary(), "--version"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out, hanim::versionLine("pha") + "\n");  // one version for the suite (core/output_policy.h)
  r = run({phaBinary(), "timeline", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(contains(r.out, "--procedure NAME")) << r.out;
  EXPECT_EQ(run({phaBinary()}).exitCode, 2);
  EXPECT_EQ(run({phaBinary(), "frobnicate"}).exitCode, 2);
  r = run({phaBinary(), "timeline", sampleProgramsDir() + "/Walks.pha", "--mode", "4"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(contains(r.err, "--mode must be 1, 2 or 3")) << r.err;
  EXPECT_EQ(run({phaBinary(), "check", sampleProgramsDir() + "/Walks.pha", "--bogus"}).exitCode, 2);
  EXPECT_EQ(run({phaBinary(), "check"}).exitCode, 2);
}

TEST(Cli, CheckTheSamples) {
  const auto r = run({phaBinary(), "check", sampleProgramsDir() + "/Walks.pha"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(contains(r.out, "ok: 3 module(s), 3 clip file(s), Walks.main plays 28 clip(s) in 25.68 s")) << r.out;
  // check exits 0 exactly when timeline would succeed: a library module (no main) is checked whole
  // (D4.11) and fails for want of its entry procedure (R4.7), saying how to name one
  const std::string turns = sampleProgramsDir() + "/basic_movements/Turns.pha";
  const auto lib = run({phaBinary(), "check", turns});
  EXPECT_EQ(lib.exitCode, 1) << lib.err;
  EXPECT_TRUE(contains(lib.err, "has no procedure 'main'")) << lib.err;
  EXPECT_TRUE(contains(lib.err, "--procedure")) << lib.err;
  EXPECT_EQ(run({phaBinary(), "timeline", turns}).exitCode, 1);
  const auto one = run({phaBinary(), "check", turns, "--procedure", "turn_left"});
  EXPECT_EQ(one.exitCode, 0) << one.err;
  EXPECT_EQ(run({phaBinary(), "timeline", turns, "--procedure", "turn_left"}).exitCode, 0);
}

TEST(Cli, CheckReportsErrorsGccStyleWithExit1) {
  Root r;
  r.installSamples();
  const std::string file =
      r.write("Bad.pha", module("<load src=\"feet_movements1.Steps\"/>\n<procedure name=\"main\">\n"
                                "  <call name=\"left_step\" duraton=\"1\"/>\n</procedure>"));
  auto res = run({phaBinary(), "check", file});
  EXPECT_EQ(res.exitCode, 1);
  EXPECT_TRUE(
      contains(res.err, file + ":5:3: error: unknown attribute 'duraton' on 'call'; did you mean 'duration'? [D4.3]"))
      << res.err;
  EXPECT_EQ(res.out, "");
  res = run({phaBinary(), "check", file, "--format", "json"});
  EXPECT_EQ(res.exitCode, 1);
  const auto j = nlohmann::json::parse(res.out);
  EXPECT_EQ(j["diagnostics"][0]["line"], 5);
  EXPECT_EQ(j["diagnostics"][0]["column"], 3);
  EXPECT_EQ(j["diagnostics"][0]["rule"], "D4.3");
  EXPECT_EQ(j["diagnostics"][0]["suggestion"], "duration");
  EXPECT_EQ(j["summary"]["errors"], 2);  // the typo and the then-missing duration
  // an unreadable file is exit 2
  res = run({phaBinary(), "check", r.path() + "/Nope.pha"});
  EXPECT_EQ(res.exitCode, 2);
  EXPECT_TRUE(contains(res.err, "cannot read")) << res.err;
  // not well-formed XML is an input problem: exit 1 with its line
  const std::string broken = r.write("Broken.pha", "<pha tickLength=\"1\">\n<procedure name=\"main\">\n</pha>\n");
  res = run({phaBinary(), "check", broken});
  EXPECT_EQ(res.exitCode, 1);
  EXPECT_TRUE(contains(res.err, broken + ":3:")) << res.err;
}

TEST(Cli, TimelineJsonOfTheSamples) {
  Root r;
  r.installSamples();
  const auto res = run({phaBinary(), "timeline", "Walks.pha", "--json", "--mode", "3"}, r.path());
  ASSERT_EQ(res.exitCode, 0) << res.err;
  const auto j = nlohmann::json::parse(res.out);
  EXPECT_EQ(j["program"], "Walks.pha");
  EXPECT_EQ(j["procedure"], "main");
  EXPECT_EQ(j["ticks"], 32.1);
  EXPECT_EQ(j["seconds"], 25.68);
  EXPECT_EQ(j["mode"], 3);
  ASSERT_EQ(j["clips"].size(), 28u);
  EXPECT_EQ(j["clips"][0]["seconds"], 0.72);
  EXPECT_EQ(j["clips"][1]["start"], 0.72);
  // turn_left's second half: 16.1 ticks x 0.8 = 12.88 s, with the given 0.5 ticks = 0.4 s
  EXPECT_EQ(j["clips"][15]["start"], 12.88);
  EXPECT_EQ(j["clips"][15]["transition"]["seconds"], 0.4);
  EXPECT_EQ(j["clips"][15]["transition"]["ticks"], 0.5);
  EXPECT_EQ(j["clips"][15]["path"], nlohmann::json::array({"Walks.main", "basic_movements.Turns.turn_left"}));
  EXPECT_EQ(j["clips"][15]["source"], "basic_movements/turn_clips.skeleton.xml");
  EXPECT_FALSE(j["clips"][27].contains("transition"));
  // automatic lengths are computed from the clips (R7.3) and filled in: no "seconds": null left
  for (size_t i = 0; i + 1 < j["clips"].size(); ++i) {
    const auto& tr = j["clips"][i]["transition"];
    ASSERT_TRUE(tr["seconds"].is_number()) << "clip " << i << ": " << tr.dump();
    EXPECT_GE(tr["seconds"].get<double>(), 0.0);
    if (tr["origin"] == "auto") {
      EXPECT_NEAR(tr["ticks"].get<double>() * 0.8, tr["seconds"].get<double>(), 1e-9);
    }
  }
  // deterministic bytes
  EXPECT_EQ(run({phaBinary(), "timeline", "Walks.pha", "--json", "--mode", "3"}, r.path()).out, res.out);
}

TEST(Cli, TimelineTableProcedureAndConfiguration) {
  auto res = run({phaBinary(), "timeline", sampleProgramsDir() + "/Walks.pha", "--procedure", "limp_walk"});
  ASSERT_EQ(res.exitCode, 0) << res.err;
  // limp_walk alone: 1.3 + 0.7 = 2 ticks = 1.6 s; right_step starts at 1.3 x 0.8 = 1.04 s
  EXPECT_TRUE(contains(res.out, "Walks.limp_walk: 2 ticks x 0.8 s = 1.6 s, 2 clips, mode 2")) << res.out;
  EXPECT_TRUE(contains(res.out, "     2     1.0400    0.5600    0.7000")) << res.out;
  // the configuration names the file and the mode; options win
  res = run({phaBinary(), "timeline", "--config", sampleProgramsDir() + "/pha.config.xml", "--json"});
  ASSERT_EQ(res.exitCode, 0) << res.err;
  EXPECT_EQ(nlohmann::json::parse(res.out)["mode"], 2);
  EXPECT_EQ(nlohmann::json::parse(res.out)["seconds"], 25.68);
  res = run({phaBinary(), "timeline", sampleProgramsDir() + "/Walks.pha", "--procedure", "nope"});
  EXPECT_EQ(res.exitCode, 1);
  EXPECT_TRUE(contains(res.err, "has no procedure 'nope'")) << res.err;
}

TEST(Cli, RepeatBombAndLimitOptions) {
  Root r;
  r.installSamples();
  const std::string file =
      r.write("Bomb.pha", module("<load src=\"feet_movements1.Steps\"/>\n<procedure name=\"main\">\n"
                                 "  <call name=\"left_step\" duration=\"1\" repeat=\"1000000000\"/>\n</procedure>"));
  auto res = run({phaBinary(), "timeline", file});
  EXPECT_EQ(res.exitCode, 1);
  EXPECT_TRUE(contains(res.err, file + ":5:3: error: expanding this call would make 1000000000 clip instances"))
      << res.err;
  const std::string six =
      r.write("Six.pha", module("<load src=\"feet_movements1.Steps\"/>\n<procedure name=\"main\">"
                                "<call name=\"left_step\" duration=\"1\" repeat=\"6\"/></procedure>"));
  EXPECT_EQ(run({phaBinary(), "check", six, "--max-clips", "6"}).exitCode, 0);
  res = run({phaBinary(), "check", six, "--max-clips", "5"});
  EXPECT_EQ(res.exitCode, 1);
  EXPECT_TRUE(contains(res.err, "over the limit of 5")) << res.err;
  EXPECT_EQ(run({phaBinary(), "check", six, "--max-clips", "many"}).exitCode, 2);
}
