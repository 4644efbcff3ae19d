// The hanim-validate program (architecture.md §4-§5): exit status, GCC-style text, the JSON shape,
// several files where one is unreadable, malformed XML, usage errors, --fix never in place.
#include "core/ogre_xml.h"
#include "tests/converters/validator/test_util.h"

#include <nlohmann/json.hpp>

#include <regex>

using namespace hanim;
using namespace hanim::test;
using nlohmann::json;

namespace {

std::string tool() {
  for (const std::string& p : {std::string(HANIM_BINARY_DIR) + "/converters/hanim-validate",
                               std::string(HANIM_BINARY_DIR) + "/hanim-validate"})
    if (fileExists(p)) return p;
  return {};
}

RunResult validateRun(std::vector<std::string> args) {
  args.insert(args.begin(), tool());
  return run(args);
}

#define NEED(path) \
  if (path.empty()) GTEST_SKIP() << "corpus not available"

}  // namespace

TEST(ValidatorCli, CleanFileExitsZeroWithASummary) {
  ASSERT_FALSE(tool().empty());
  const std::string f = corpusFile("x3d/HAnim2SpecificationLOA3Invisible.x3d");
  NEED(f);
  const RunResult r = validateRun({f});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("humanoid 'humanoid' version '2.0', loa 3 (complete 3), 94 joints: 0 errors, 0 warnings"),
            std::string::npos)
      << r.out;
  // notes only (unknown feature points), each in GCC style
  const std::regex gcc("^[^:]+:[0-9]+:[0-9]+: (error|warning|note): .+ \\[[a-z0-9.-]+\\]$");
  size_t lines = 0;
  for (size_t b = 0, e; b < r.err.size(); b = e + 1) {
    e = r.err.find('\n', b);
    const std::string line = r.err.substr(b, e - b);
    EXPECT_TRUE(std::regex_match(line, gcc)) << line;
    EXPECT_NE(line.find(": note: "), std::string::npos) << line;
    ++lines;
  }
  EXPECT_GT(lines, 0u);
}

TEST(ValidatorCli, ErrorsExitOneAndWerrorCountsWarnings) {
  const std::string bad = corpusFile("x3d/JoeKick.x3d"), warn = corpusFile("x3d/HAnim1SpecificationLOA3Animation.x3d");
  NEED(bad);
  EXPECT_EQ(validateRun({bad}).exitCode, 1);
  // 1.x names: warnings only
  EXPECT_EQ(validateRun({warn}).exitCode, 0);
  EXPECT_EQ(validateRun({warn, "--werror"}).exitCode, 1);
}

TEST(ValidatorCli, JsonShape) {
  const std::string f = corpusFile("x3d/JoeKick.x3d");
  NEED(f);
  const RunResult r = validateRun({"--format", "json", f});
  EXPECT_EQ(r.exitCode, 1);
  const json j = json::parse(r.out);
  ASSERT_TRUE(j["files"].is_array());
  ASSERT_EQ(j["files"].size(), 1u);
  const json& e = j["files"][0];
  EXPECT_EQ(e["file"], f);
  EXPECT_EQ(e["humanoid"], "Kick");
  EXPECT_EQ(e["version"], "2.0");
  EXPECT_EQ(e["loa"]["declared"], 3);
  // l_sternoclavicular has no standard name, so LOA 2 and up are incomplete: complete 1
  EXPECT_EQ(e["loa"]["complete"], 1);
  EXPECT_EQ(e["joints"], 94);
  size_t errors = 0, warnings = 0, notes = 0;
  bool mismatch = false;
  for (const json& d : e["diagnostics"]) {
    for (const char* key : {"severity", "rule", "line", "column", "message"}) EXPECT_TRUE(d.contains(key)) << key;
    const std::string s = d["severity"];
    errors += s == "error", warnings += s == "warning", notes += s == "note";
    if (d["rule"] == "skin.count-mismatch") {
      mismatch = true;
      EXPECT_EQ(d["node"], "Joe_l_elbow");
      EXPECT_GT(d["line"].get<int>(), 0);
    }
  }
  EXPECT_TRUE(mismatch);
  EXPECT_EQ(e["summary"]["errors"], errors);
  EXPECT_EQ(e["summary"]["warnings"], warnings);
  EXPECT_EQ(e["summary"]["notes"], notes);
  EXPECT_TRUE(r.err.empty()) << "JSON mode keeps stderr for fix notes only: " << r.err;
  // deterministic output
  EXPECT_EQ(validateRun({"--format", "json", f}).out, r.out);
}

TEST(ValidatorCli, SeveralFilesOneUnreadable) {
  const std::string a = corpusFile("x3d/JohnJoint.x3d"), b = corpusFile("x3d/KoreanCharacter09Ru.x3d");
  NEED(a);
  TempDir t;
  const std::string missing = t.file("nope.x3d");
  const RunResult r = validateRun({"--format", "json", a, missing, b});
  EXPECT_EQ(r.exitCode, 2) << "an unreadable file wins over errors";
  const json j = json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 3u);
  EXPECT_EQ(j["files"][0]["summary"]["errors"], 0);
  EXPECT_EQ(j["files"][1]["file"], missing);
  ASSERT_EQ(j["files"][1]["diagnostics"].size(), 1u);
  EXPECT_EQ(j["files"][1]["diagnostics"][0]["rule"], "io");
  EXPECT_TRUE(j["files"][1]["humanoid"].is_null());
  // the file after the unreadable one is still checked: Ru's hips are under the root
  bool hips = false;
  for (const json& d : j["files"][2]["diagnostics"]) hips |= d["rule"] == "hierarchy.parent";
  EXPECT_TRUE(hips);
}

TEST(ValidatorCli, MalformedXmlIsOneErrorWithItsPlace) {
  TempDir t;
  const std::string f = t.file("broken.x3d");
  writeText(f, "<X3D version='4.0'>\n<Scene>\n<HAnimHumanoid name='a'>\n</Scene>\n</X3D>\n");
  const RunResult r = validateRun({f});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(f + ":4:"), std::string::npos) << r.err;  // the mismatched </Scene>
  EXPECT_NE(r.err.find("[xml]"), std::string::npos);
}

// Found by the validator fuzz target: a number field cut inside a UTF-8 character in the message's
// excerpt made --format json abort; the report is valid JSON and quotes whole characters.
TEST(ValidatorCli, JsonOfAMessageQuotingMultibyteInput) {
  TempDir t;
  const std::string f = t.file("bytes.x3d");
  writeText(f,
            "<X3D version='4.0'><Scene><HAnimHumanoid name='a' version='2.0'>\n"
            "<HAnimJoint name='humanoid_root' containerField='skeleton' center='0.9\xEF\xAF\xAF\xEB\xBB\xBB\xEE\xBE\xBE"
            "\xEF\xAF\xAF\xEB\xBB\xBB\xEE\xBE\xBE'/>\n</HAnimHumanoid></Scene></X3D>\n");
  const RunResult r = validateRun({"--format", "json", f});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  const json j = json::parse(r.out);  // throws on invalid UTF-8
  bool quoted = false;
  for (const json& d : j["files"][0]["diagnostics"])
    if (d["rule"] == "x3d.number")
      quoted = d["message"].get<std::string>().find(
                   "near '0.9\xEF\xAF\xAF\xEB\xBB\xBB\xEE\xBE\xBE\xEF\xAF\xAF\xEB\xBB\xBB'") != std::string::npos;
  EXPECT_TRUE(quoted) << r.out;
}

TEST(ValidatorCli, NeitherX3dNorSkeleton) {
  TempDir t;
  const std::string f = t.file("mesh.xml");
  writeText(f, "<mesh/>\n");
  const RunResult r = validateRun({f});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("[input.kind]"), std::string::npos) << r.err;
}

TEST(ValidatorCli, UsageErrors) {
  EXPECT_EQ(validateRun({}).exitCode, 2);
  EXPECT_EQ(validateRun({"--loa", "7", "x.x3d"}).exitCode, 2);
  EXPECT_EQ(validateRun({"--format", "xml", "x.x3d"}).exitCode, 2);
  EXPECT_EQ(validateRun({"--bogus", "x.x3d"}).exitCode, 2);
  EXPECT_EQ(validateRun({"--fix", "x.x3d"}).exitCode, 2) << "--fix needs -o";
  EXPECT_EQ(validateRun({"--help"}).exitCode, 0);
}

TEST(ValidatorCli, LoaOption) {
  const std::string f = corpusFile("x3d/HAnim2SpecificationLOA3Invisible.x3d");
  NEED(f);
  const RunResult r = validateRun({"--format", "json", "--loa", "4", f});
  const json j = json::parse(r.out);
  size_t incomplete = 0;
  for (const json& d : j["files"][0]["diagnostics"]) incomplete += d["rule"] == "loa.incomplete";
  EXPECT_EQ(incomplete, 1u);
  EXPECT_EQ(r.exitCode, 0) << "warnings only";
  EXPECT_EQ(validateRun({"--loa", "4", "--werror", f}).exitCode, 1);
}

TEST(ValidatorCli, FixWritesACorrectedCopyNeverInPlace) {
  const std::string src = corpusFile("x3d/HAnim1SpecificationLOA3Animation.x3d");
  NEED(src);
  TempDir t;
  const std::string in = t.file("old.x3d"), out = t.file("new.x3d");
  writeText(in, readText(src));
  EXPECT_EQ(validateRun({in, "--fix", "-o", in}).exitCode, 2) << "never in place";
  EXPECT_EQ(readText(in), readText(src));
  const RunResult r = validateRun({in, "--fix", "-o", out});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  ASSERT_TRUE(fileExists(out));
  EXPECT_EQ(readText(in), readText(src)) << "input untouched";
  EXPECT_NE(r.err.find("96 name(s) renamed"), std::string::npos) << r.err;  // 48 joints + their 48 segments
  // the copy has no alias left and no new problem: same counts minus the 48 name.alias and the 48
  // segment.name warnings
  const RunResult again = validateRun({"--format", "json", out});
  const RunResult before = validateRun({"--format", "json", in});
  const json a = json::parse(again.out), b = json::parse(before.out);
  for (const json& d : a["files"][0]["diagnostics"]) {
    EXPECT_NE(d["rule"], "name.alias") << d.dump();
    EXPECT_NE(d["rule"], "segment.name") << d.dump();
  }
  EXPECT_EQ(a["files"][0]["summary"]["errors"], 0);
  EXPECT_EQ(a["files"][0]["summary"]["warnings"].get<int>(), b["files"][0]["summary"]["warnings"].get<int>() - 96);
  // the ROUTEs follow the renamed DEFs: the reader finds every ROUTE target (no x3d.route warning)
  for (const json& d : a["files"][0]["diagnostics"]) EXPECT_NE(d["rule"], "x3d.route") << d.dump();
  // an existing output is replaced only with --force
  const std::string first = readText(out);
  EXPECT_NE(validateRun({in, "--fix", "-o", out}).exitCode, 0);
  EXPECT_EQ(readText(out), first);
  EXPECT_EQ(validateRun({in, "--fix", "-o", out, "--force"}).exitCode, 0);
  EXPECT_EQ(readText(out), first) << "deterministic";
}

TEST(ValidatorCli, SkeletonXmlInput) {
  TempDir t;
  const std::string f = t.file("Tiny.skeleton.xml");
  writeText(f,
            "<skeleton blendmode=\"average\">\n<bones>\n"
            "<bone id=\"0\" name=\"humanoid_root\"><position x=\"0\" y=\"0.9\" z=\"0\"/><rotation angle=\"0.5\"><axis "
            "x=\"0\" y=\"1\" z=\"0\"/></rotation></bone>\n"
            "<bone id=\"1\" name=\"l_ankle\"><position x=\"0.1\" y=\"-0.8\" z=\"0\"/><rotation angle=\"0\"><axis "
            "x=\"1\" y=\"0\" z=\"0\"/></rotation></bone>\n"
            "</bones>\n<bonehierarchy>\n<boneparent bone=\"l_ankle\" "
            "parent=\"humanoid_root\"/>\n</bonehierarchy>\n</skeleton>\n");
  const RunResult r = validateRun({"--format", "json", f});
  EXPECT_EQ(r.exitCode, 1) << r.out;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["files"][0]["humanoid"], "Tiny");
  EXPECT_TRUE(j["files"][0]["version"].is_null());
  std::set<std::string> rules;
  for (const json& d : j["files"][0]["diagnostics"]) rules.insert(d["rule"].get<std::string>());
  EXPECT_TRUE(rules.count("pose.rotation")) << "0.5 rad bind rotation on the root (R3.3)";
  EXPECT_TRUE(rules.count("name.alias")) << "l_ankle";
  EXPECT_EQ(j["files"][0]["diagnostics"][0]["line"], 3) << "sorted by line: the root bone's line";
}

namespace {
std::string converter() {
  const std::string p = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";
  return fileExists(p) ? p : std::string();
}
}  // namespace

TEST(ValidatorCli, ConvertedSkeletonOfACleanFileIsClean) {
  const std::string src = corpusFile("x3d/HAnim2SpecificationLOA3Invisible.x3d");
  NEED(src);
  if (converter().empty()) GTEST_SKIP() << "x3d2ogre not built";
  TempDir t;
  ASSERT_EQ(run({converter(), src, "-o", t.path()}).exitCode, 0);
  const std::string sk = t.file("HAnim2SpecificationLOA3Invisible.skeleton.xml");
  const RunResult r = validateRun({"--werror", sk});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("94 joints: 0 errors, 0 warnings"), std::string::npos) << r.out;
}

TEST(ValidatorCli, FixedFileConvertsToTheSameJointPositions) {
  const std::string src = corpusFile("x3d/HAnim1SpecificationLOA3Animation.x3d");
  NEED(src);
  if (converter().empty()) GTEST_SKIP() << "x3d2ogre not built";
  TempDir t;
  const std::string in = t.file("Figure.x3d"), fixedDir = t.file("fixed"), origDir = t.file("orig");
  writeText(in, readText(src));
  ASSERT_EQ(validateRun({in, "--fix", "-o", t.file("Fixed.x3d")}).exitCode, 0);
  ASSERT_EQ(run({"mkdir", fixedDir, origDir}).exitCode, 0);
  ASSERT_EQ(run({converter(), "--clips-only", in, "-o", origDir}).exitCode, 0);
  ASSERT_EQ(run({converter(), "--clips-only", t.file("Fixed.x3d"), "-o", fixedDir}).exitCode, 0);
  const SkeletonFile a = readSkeletonXmlFile(origDir + "/Figure.skeleton.xml");
  const SkeletonFile b = readSkeletonXmlFile(fixedDir + "/Fixed.skeleton.xml");
  ASSERT_EQ(a.skeleton.bones.size(), 94u);
  ASSERT_EQ(b.skeleton.bones.size(), a.skeleton.bones.size());
  // the converter maps 1.x names to 2.0 names itself, so both give the same bones and bind pose
  const auto ma = a.skeleton.bindModel(), mb = b.skeleton.bindModel();
  for (size_t i = 0; i < a.skeleton.bones.size(); ++i) {
    const int j = b.skeleton.find(a.skeleton.bones[i].name);
    ASSERT_GE(j, 0) << a.skeleton.bones[i].name;
    EXPECT_EQ(ma[i].translation, mb[size_t(j)].translation) << a.skeleton.bones[i].name;
  }
  // and the clips reach the renamed DEFs through the rewritten ROUTEs: same clips, same tracks
  ASSERT_EQ(a.clips.size(), b.clips.size());
  for (size_t c = 0; c < a.clips.size(); ++c)
    EXPECT_EQ(a.clips[c].tracks.size(), b.clips[c].tracks.size()) << a.clips[c].name;
}

TEST(ValidatorCli, MessyInputGivesDiagnosticsNotACrash) {
  TempDir t;
  const std::string f = t.file("odd.x3d");
  writeText(f, R"X3D(<X3D version='4.0' profile='Interchange'><Scene>
<HAnimHumanoid name='odd' loa='abc' version='2.0'>
<HAnimJoint DEF='hanim_humanoid_root' name='humanoid_root' containerField='skeleton' center='0 nan 0' rotation='0 0 0 5'>
 <HAnimJoint DEF='hanim_sacroiliac' name='sacroiliac' center='0 1 0' skinCoordIndex='-1 5' skinCoordWeight='1 x'>
  <HAnimJoint USE='hanim_humanoid_root'/>
  <HAnimSegment name='pelvis'><HAnimJoint name='l_hip' center='0.1 0.9 0'/><HAnimSegment name='x_seg'/></HAnimSegment>
  <Transform/>
 </HAnimJoint>
</HAnimJoint>
<HAnimJoint USE='hanim_sacroiliac' containerField='joints'/>
<HAnimJoint USE='hanim_sacroiliac' containerField='joints'/>
<HAnimSite name='nosuffix' containerField='skeleton' translation='0 -1 0'/>
<HAnimHumanoid name='inner'/>
</HAnimHumanoid>
<HAnimMotion/>
</Scene></X3D>
)X3D");
  writeText(t.file("empty.x3d"), "");
  const RunResult r = validateRun({"--format", "json", f, t.file("empty.x3d")});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 3u) << "two humanoids in odd.x3d, one entry for empty.x3d";
  std::set<std::string> rules;
  for (const json& e : j["files"])
    for (const json& d : e["diagnostics"]) rules.insert(d["rule"].get<std::string>());
  for (const char* id :
       {"x3d.number", "skin.count-mismatch", "skin.no-coord", "hierarchy.use", "hierarchy.joint-in-segment",
        "hierarchy.segment-in-segment", "hierarchy.child", "joints.duplicate", "site.suffix", "pose.ground",
        "humanoid.nested", "hierarchy.root", "component.missing", "xml"})
    EXPECT_TRUE(rules.count(id)) << id;
}
