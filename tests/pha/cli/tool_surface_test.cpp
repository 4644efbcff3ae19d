// The suite's tools behave as one (architecture.md §4): one version line; a --help that lists
// every option the tool accepts (each one, given alone with a value of its kind, is accepted) and
// an unknown option refused with exit 2; the one output policy of core/output_policy.h — an
// existing output refused without --force with the same message, rule and exit status in every
// tool, missing output folders made, and an output name whose extension does not fit its format
// refused before any work.
#include "core/output_policy.h"
#include "tests/pha/support/pha_fixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

namespace hanim::pha::test {
namespace {

using hanim::test::fileExists;
using hanim::test::readText;
using hanim::test::run;
using hanim::test::RunResult;
using hanim::test::TempDir;

const std::string kBin = HANIM_BINARY_DIR;
const std::string kX3d2ogre = kBin + "/converters/x3d2ogre";
const std::string kValidate = kBin + "/converters/hanim-validate";
const std::string kBvh2hanim = kBin + "/converters/bvh2hanim";
const std::string kPhaView = kBin + "/viewer/pha-view";
const std::string kPhaStudio = kBin + "/viewer/pha-studio";
const std::string kTomas = std::string(HANIM_SOURCE_DIR) + "/samples/humanoids/Tomas.x3d";

std::string walks() { return sampleProgramsDir() + "/Walks.pha"; }

/// A tool and the arguments before its options (the pha subcommand).
struct Tool {
  std::string name;                 ///< as --version names it
  std::vector<std::string> prefix;  ///< program and subcommand
};

std::vector<Tool> tools() {
  std::vector<Tool> t = {{"x3d2ogre", {kX3d2ogre}},          {"hanim-validate", {kValidate}},
                         {"bvh2hanim", {kBvh2hanim}},        {"pha", {phaBinary(), "check"}},
                         {"pha", {phaBinary(), "timeline"}}, {"pha", {phaBinary(), "bake"}},
                         {"pha", {phaBinary(), "analyze"}}};
  if (fileExists(kPhaView)) t.push_back({"pha-view", {kPhaView}});
  if (fileExists(kPhaStudio)) t.push_back({"pha-studio", {kPhaStudio}});
  return t;
}

RunResult runTool(const Tool& tool, std::vector<std::string> args) {
  std::vector<std::string> argv = tool.prefix;
  argv.insert(argv.end(), args.begin(), args.end());
  return run(argv);
}

/// The options of a --help text: each line "  -x, --long VALUE   help" gives its spellings and
/// placeholder.
struct Listed {
  std::vector<std::string> spellings;
  std::string placeholder;
};
std::vector<Listed> listedOptions(const std::string& help) {
  std::vector<Listed> v;
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  -", 0) != 0) continue;
    // "  SPELLING[, SPELLING] [PLACEHOLDER]" up to two spaces (or the end: a long head has its
    // help on the next line)
    const std::string head =
        line.substr(2, line.find("  ", 2) == std::string::npos ? std::string::npos : line.find("  ", 2) - 2);
    std::istringstream words(head);
    Listed l;
    for (std::string w; words >> w;) {
      if (w.back() == ',') w.pop_back();
      if (w[0] == '-' && l.placeholder.empty())
        l.spellings.push_back(w);
      else
        l.placeholder = w;
    }
    if (!l.spellings.empty()) v.push_back(l);
  }
  return v;
}

/// A value of the kind `placeholder` asks for.
std::string sampleValue(const std::string& placeholder) {
  if (placeholder.empty()) return "";
  if (const size_t bar = placeholder.find('|'); bar != std::string::npos) return placeholder.substr(0, bar);
  if (placeholder == "WxH") return "320x240";
  if (placeholder == "DIR") return ".";
  if (placeholder == "N" || placeholder == "F" || placeholder == "T" || placeholder == "T0" || placeholder == "T1" ||
      placeholder == "DEG_PER_S")
    return "2";
  if (placeholder == "json") return "json";
  if (placeholder == "NAME=VALUE") return "steps=6";
  return "x";
}

TEST(ToolSurface, OneVersionLineForTheSuite) {
  for (const Tool& t : tools()) {
    const RunResult r = runTool(t, {"--version"});
    EXPECT_EQ(r.exitCode, 0) << t.prefix.back();
    EXPECT_EQ(r.out, versionLine(t.name) + "\n") << t.prefix.back();
  }
}

TEST(ToolSurface, HelpListsEveryOptionTheToolAcceptsAndNoOther) {
  for (const Tool& t : tools()) {
    const RunResult h = runTool(t, {"--help"});
    ASSERT_EQ(h.exitCode, 0) << t.prefix.back() << h.err;
    const std::vector<Listed> listed = listedOptions(h.out);
    EXPECT_GE(listed.size(), 3u) << h.out;
    for (const Listed& l : listed)
      for (const std::string& spelling : l.spellings) {
        std::vector<std::string> args{spelling};
        if (!l.placeholder.empty()) args.push_back(sampleValue(l.placeholder));
        if (spelling != "--help" && spelling != "-h") args.push_back("--help");
        const RunResult r = runTool(t, args);
        EXPECT_EQ(r.exitCode, 0) << t.prefix.back() << " " << spelling << " " << sampleValue(l.placeholder) << ": "
                                 << r.err;
      }
    const RunResult bogus = runTool(t, {"--frobnicate", "--help"});
    EXPECT_EQ(bogus.exitCode, 2) << t.prefix.back();
    EXPECT_NE(bogus.err.find("unknown option '--frobnicate'"), std::string::npos) << bogus.err;
  }
  // the options every program-playing tool shares have one spelling
  for (const std::vector<std::string>& prefix :
       std::vector<std::vector<std::string>>{{phaBinary(), "bake"}, {phaBinary(), "analyze"}, {kPhaView}}) {
    if (!fileExists(prefix[0])) continue;
    std::vector<std::string> argv = prefix;
    argv.push_back("--help");
    const std::string help = run(argv).out;
    for (const char* o :
         {"--root", "--procedure", "--arg", "--mode", "--weight", "--slerp", "--spline", "--pair-only", "--speed-floor",
          "--root-motion", "--no-transitions", "--max-clips", "--max-depth", "--diagnostics", "--model"})
      EXPECT_TRUE(help.find(std::string("  ") + o + " ") != std::string::npos ||
                  help.find(std::string("  ") + o + "\n") != std::string::npos ||
                  help.find(std::string("  ") + o + ",") != std::string::npos)
          << prefix.back() << " " << o;
  }
}

/// Every tool's refusal of an existing output: the same line, the same exit status.
void expectExistsRefusal(const RunResult& r, const std::string& path, const std::string& what) {
  EXPECT_EQ(r.exitCode, kExitUsage) << what << r.err;
  EXPECT_NE(r.err.find(path + ": error: " + kOutputExists + " [io.exists]"), std::string::npos) << what << r.err;
}

TEST(ToolSurface, AnExistingOutputIsRefusedAlikeEverywhereAndKept) {
  TempDir dir;
  const std::string models = dir.file("models");
  ASSERT_EQ(run({kX3d2ogre, kTomas, "-o", models}).exitCode, 0);
  const std::string skeleton = models + "/Tomas.skeleton.xml";
  const std::string taken = dir.file("taken");
  hanim::test::writeText(taken + ".skeleton.xml", "mine\n");
  hanim::test::writeText(taken + ".png", "mine\n");
  hanim::test::writeText(taken + ".x3d", "mine\n");
  hanim::test::writeText(taken + ".pha", "mine\n");

  expectExistsRefusal(run({kX3d2ogre, kTomas, "-o", models}), skeleton, "x3d2ogre");
  expectExistsRefusal(run({phaBinary(), "bake", walks(), "--model", skeleton, "-o", taken + ".skeleton.xml"}),
                      taken + ".skeleton.xml", "pha bake");
  expectExistsRefusal(run({phaBinary(), "analyze", walks(), "--model", skeleton, "--plot", taken + ".png"}),
                      taken + ".png", "pha analyze");
  expectExistsRefusal(run({kValidate, kTomas, "--fix", "-o", taken + ".x3d"}), taken + ".x3d", "hanim-validate");
  {
    const std::string bvh = dir.file("taken.bvh");  // a one-joint capture that would write taken.x3d
    hanim::test::writeText(bvh,
                           "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
                           "End Site\n{\nOFFSET 0 170 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n");
    expectExistsRefusal(run({kBvh2hanim, bvh, "-o", dir.path()}), taken + ".x3d", "bvh2hanim");
  }
  if (fileExists(kPhaView))  // checked before any display is opened
    expectExistsRefusal(
        run({kPhaView, walks(), "--model", models + "/Tomas.mesh.xml", "--offscreen", "--screenshot", taken + ".png"}),
        taken + ".png", "pha-view");
  if (fileExists(kPhaStudio)) {
    expectExistsRefusal(run({kPhaStudio, walks(), "--resave", taken + ".pha"}), taken + ".pha", "pha-studio --resave");
    expectExistsRefusal(
        run({kPhaStudio, walks(), "--model", models + "/Tomas.mesh.xml", "--screenshot", taken + ".png"}),
        taken + ".png", "pha-studio --screenshot");
  }
  for (const char* ext : {".skeleton.xml", ".png", ".x3d", ".pha"}) EXPECT_EQ(readText(taken + ext), "mine\n");
}

TEST(ToolSurface, MissingOutputFoldersAreMade) {
  TempDir dir;
  const std::string models = dir.file("a/b/models");
  ASSERT_EQ(run({kX3d2ogre, kTomas, "-o", models}).exitCode, 0);
  const std::string skeleton = models + "/Tomas.skeleton.xml";
  EXPECT_TRUE(fileExists(skeleton));
  const auto bake = run({phaBinary(), "bake", walks(), "--model", skeleton, "-o", dir.file("c/d/w.skeleton.xml")});
  EXPECT_EQ(bake.exitCode, 0) << bake.err;
  EXPECT_TRUE(fileExists(dir.file("c/d/w.skeleton.xml")));
  const auto plot = run({phaBinary(), "analyze", walks(), "--model", skeleton, "--plot", dir.file("e/p.png")});
  EXPECT_EQ(plot.exitCode, 0) << plot.err;
  EXPECT_TRUE(fileExists(dir.file("e/p.png")));
  const auto fix = run({kValidate, kTomas, "--fix", "-o", dir.file("f/g/fixed.x3d")});
  EXPECT_LE(fix.exitCode, 1) << fix.err;  // the verdict on Tomas; the copy is written either way
  EXPECT_TRUE(fileExists(dir.file("f/g/fixed.x3d"))) << fix.err;
}

TEST(ToolSurface, AnOutputNameMustFitItsFormat) {
  TempDir dir;
  const std::string models = dir.file("models");
  ASSERT_EQ(run({kX3d2ogre, kTomas, "-o", models}).exitCode, 0);
  const std::string skeleton = models + "/Tomas.skeleton.xml";
  const auto refused = [&](const RunResult& r, const std::string& path) {
    EXPECT_EQ(r.exitCode, kExitUsage) << r.err;
    EXPECT_NE(r.err.find(path + ": error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("[io.extension]"), std::string::npos) << r.err;
    EXPECT_FALSE(fileExists(path));
  };
  refused(run({phaBinary(), "bake", walks(), "--model", skeleton, "-o", dir.file("walks.dae")}), dir.file("walks.dae"));
  refused(run({phaBinary(), "bake", walks(), "--model", skeleton, "-o", dir.file("w.x3d"), "--format", "gltf"}),
          dir.file("w.x3d"));
  refused(run({phaBinary(), "analyze", walks(), "--model", skeleton, "--plot", dir.file("p.jpg")}), dir.file("p.jpg"));
  if (fileExists(kPhaView))
    refused(run({kPhaView, walks(), "--model", models + "/Tomas.mesh.xml", "--offscreen", "--screenshot",
                 dir.file("s.bmp")}),
            dir.file("s.bmp"));
  // the extension alone picks the format
  const auto glb = run({phaBinary(), "bake", walks(), "--model", models + "/Tomas.mesh.xml", "-o", dir.file("w.glb")});
  EXPECT_EQ(glb.exitCode, 0) << glb.err;
  EXPECT_EQ(readText(dir.file("w.glb")).substr(0, 4), "glTF");
}

// --diagnostics json: the diagnostics as one JSON document on stdout (architecture.md §5), the
// same objects in pha and pha-view; the file's place is kept (R11.4: a transition of 7 at line 2).
TEST(ToolSurface, DiagnosticsAsJsonInPhaAndPhaView) {
  TempDir dir;
  hanim::test::writeText(dir.file("pha.config.xml"), "<phaConfig>\n  <transition value=\"7\"/>\n</phaConfig>\n");
  hanim::test::writeText(dir.file("P.pha"),
                         "<?xml version=\"1.0\"?>\n<pha tickLength=\"1\">\n<procedure name=\"main\">"
                         "<call name=\"nowhere\" duration=\"1\"/></procedure>\n</pha>\n");
  std::vector<std::vector<std::string>> runs = {{phaBinary(), "check", dir.file("P.pha"), "--diagnostics", "json"}};
  if (fileExists(kPhaView)) runs.push_back({kPhaView, dir.file("P.pha"), "--diagnostics", "json"});
  for (const std::vector<std::string>& argv : runs) {
    const RunResult r = run(argv);
    EXPECT_EQ(r.exitCode, 1) << argv[0] << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_GE(j["diagnostics"].size(), 1u) << r.out;
    const nlohmann::json& d = j["diagnostics"][0];
    EXPECT_EQ(d["severity"], "error");
    EXPECT_EQ(d["rule"], "R11.4");
    EXPECT_EQ(d["file"], dir.file("pha.config.xml"));
    EXPECT_EQ(d["line"], 2);
    EXPECT_GE(j["summary"]["errors"].get<int>(), 1);
  }
}

// R10.2: the entry's params from --arg in every program-playing tool, from <arg> in
// pha.config.xml under them; a required param not given is an error naming the option.
TEST(ToolSurface, EntryArgumentsFromTheCommandLineAndTheConfiguration) {
  Root r;
  r.installSamples();
  r.write("A.pha", module("<load src=\"feet_movements1.Steps\"/>\n<procedure name=\"main\"><param name=\"reps\"/>"
                          "<param name=\"side\" default=\"left\"/>\n"
                          "  <call name=\"{side}_step\" duration=\"1\" repeat=\"{reps}\"/>\n</procedure>"));
  const std::string a = r.path() + "/A.pha";
  RunResult t = run({phaBinary(), "timeline", a, "--json"});
  EXPECT_EQ(t.exitCode, 1) << t.err;
  EXPECT_NE(t.err.find("param 'reps' of the entry procedure 'A.main' has no default; give it with --arg reps=VALUE "
                       "[R10.2]"),
            std::string::npos)
      << t.err;
  t = run({phaBinary(), "timeline", a, "--json", "--arg", "reps=2", "--arg=side=right"});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  nlohmann::json j = nlohmann::json::parse(t.out);
  EXPECT_EQ(j["arguments"]["reps"], 2);
  EXPECT_EQ(j["arguments"]["side"], "right");
  ASSERT_EQ(j["clips"].size(), 2u);
  EXPECT_EQ(j["clips"][1]["clip"], "feet_movements1.Steps.right_step");
  // the text table shows the arguments on every row
  t = run({phaBinary(), "timeline", a, "--arg", "reps=1"});
  EXPECT_NE(t.out.find("[A.main]  {A.main: reps=1, side='left'}"), std::string::npos) << t.out;
  // pha.config.xml's <arg>, and --arg winning over it
  r.write("pha.config.xml",
          "<phaConfig>\n  <arg name=\"reps\" value=\"3\"/>\n  <arg name=\"side\" value=\"right\"/>\n"
          "</phaConfig>\n");
  t = run({phaBinary(), "timeline", a, "--json", "--arg", "side=left"});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  j = nlohmann::json::parse(t.out);
  EXPECT_EQ(j["clips"].size(), 3u);
  EXPECT_EQ(j["clips"][0]["clip"], "feet_movements1.Steps.left_step");
  // check, bake and analyze take it too; a malformed or repeated --arg is a usage error
  EXPECT_EQ(run({phaBinary(), "check", a, "--arg", "reps=1"}).exitCode, 0);
  const RunResult bad = run({phaBinary(), "check", a, "--arg", "reps"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("--arg takes NAME=VALUE"), std::string::npos) << bad.err;
  EXPECT_EQ(run({phaBinary(), "check", a, "--arg", "reps=1", "--arg", "reps=2"}).exitCode, 2);
  const RunResult unknown = run({phaBinary(), "check", a, "--arg", "rpes=1"});
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_NE(unknown.err.find("did you mean 'reps'?"), std::string::npos) << unknown.err;
  TempDir out;
  const RunResult bake =
      run({phaBinary(), "bake", a, "--arg", "reps=2", "--model", kTomas, "-o", out.file("A.skeleton.xml")});
  EXPECT_EQ(bake.exitCode, 0) << bake.err;
  if (fileExists(kPhaView)) {
    // reps from the configuration
    const RunResult v = run({kPhaView, a, "--model", kTomas, "--arg", "side=right", "--offscreen", "--time", "0.5",
                             "--screenshot", out.file("a.png")});
    EXPECT_EQ(v.exitCode, 0) << v.err;
    std::filesystem::remove(r.path() + "/pha.config.xml");
    const RunResult missing = run({kPhaView, a, "--model", kTomas, "--arg", "side=right", "--offscreen", "--time",
                                   "0.5", "--screenshot", out.file("b.png")});
    EXPECT_EQ(missing.exitCode, 1) << missing.err;
    EXPECT_NE(missing.err.find("--arg reps=VALUE"), std::string::npos) << missing.err;
  }
}

}  // namespace
}  // namespace hanim::pha::test
