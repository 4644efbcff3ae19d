// The bvh2hanim command line (architecture.md §4, docs/bvh2hanim.md): the report's contents for
// the corpus captures (names, folding, the LeftShoulder trap, units, turning), bad input (a clear
// error with file, line and column, exit 1, nothing written), the output policy, user name maps,
// --units, -j, determinism.
#include "tests/converters/bvh2hanim/test_figure.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <map>

using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/bvh2hanim";
const std::string kValidate = std::string(HANIM_BINARY_DIR) + "/converters/hanim-validate";

std::map<std::string, std::string> namesOf(const nlohmann::json& file) {
  std::map<std::string, std::string> m;
  for (const auto& j : file["joints"]) m[j["bvh"]] = j["hanim"];
  return m;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST(Bvh2hanimCli, CmuReportNamesFoldsAndScales) {
  const std::string in = corpusFile("bvh/ad_cmu1_jumping_jacks.bvh");
  if (in.empty()) GTEST_SKIP() << "corpus not available";
  TempDir dir;
  const RunResult r = run({kTool, in, "-o", dir.path(), "--report", "json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json f = nlohmann::json::parse(r.out)["files"][0];
  EXPECT_EQ(f["file"], in);
  EXPECT_EQ(f["output"], dir.file("ad_cmu1_jumping_jacks.x3d"));
  EXPECT_EQ(f["map"], "cmu");
  EXPECT_DOUBLE_EQ(f["scale"].get<double>(), 0.056444);  // the CMU FAQ's unit
  EXPECT_EQ(f["frames"], 125);
  EXPECT_DOUBLE_EQ(f["frameTime"].get<double>(), 0.03333);
  EXPECT_FALSE(f["turned"].get<bool>());
  const auto names = namesOf(f);
  EXPECT_EQ(names.size(), 31u);  // every BVH joint (the corpus README: 30 joints and the root)
  EXPECT_EQ(names.at("Hips"), "humanoid_root");
  EXPECT_EQ(names.at("LHipJoint"), "humanoid_root");  // folded: zero offset, never turned
  EXPECT_EQ(names.at("LeftHip"), "l_hip");
  EXPECT_EQ(names.at("LeftAnkle"), "l_talocrural");
  EXPECT_EQ(names.at("LeftCollar"), "l_sternoclavicular");
  EXPECT_EQ(names.at("LeftShoulder"), "l_shoulder");  // the upper arm in this family
  EXPECT_EQ(names.at("LeftElbow"), "l_elbow");
  EXPECT_EQ(names.at("lhand"), "l_radiocarpal");  // folded into the wrist
  EXPECT_EQ(names.at("RightShoulder"), "r_shoulder");
  const std::vector<std::string> unmapped = f["unmapped"];
  EXPECT_EQ(unmapped, (std::vector<std::string>{"LHipJoint", "RHipJoint", "lhand", "rhand"}));
  EXPECT_NE(r.err.find("ad_cmu1_jumping_jacks.bvh:6:2: note: the helper joint 'LHipJoint'"), std::string::npos)
      << r.err;
  const std::string x3d = readText(dir.file("ad_cmu1_jumping_jacks.x3d"));
  EXPECT_NE(x3d.find("<TimeSensor DEF='ad_cmu1_jumping_jacks'"), std::string::npos);
  EXPECT_NE(x3d.find("name='skull_vertex_tip'"), std::string::npos);  // the head's End Site
  // the clip: 124 frame times of 0.03333 s
  EXPECT_NE(x3d.find("cycleInterval='4.13292'"), std::string::npos) << x3d.substr(0, 2000);
}

TEST(Bvh2hanimCli, MixamoNamedZUpCaptureIsTurnedAndItsShoulderIsTheClavicle) {
  const std::string in = corpusFile("bvh/ad_fair1_dab.bvh");
  if (in.empty()) GTEST_SKIP() << "corpus not available";
  TempDir dir;
  const RunResult r = run({kTool, in, "-o", dir.path(), "--report", "json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json f = nlohmann::json::parse(r.out)["files"][0];
  EXPECT_EQ(f["map"], "mixamo");
  EXPECT_TRUE(f["turned"].get<bool>());
  EXPECT_NE(r.err.find("[bvh.up]"), std::string::npos);
  const auto names = namesOf(f);
  EXPECT_EQ(names.at("LeftShoulder"), "l_sternoclavicular");  // the clavicle in this family
  EXPECT_EQ(names.at("LeftArm"), "l_shoulder");
  EXPECT_EQ(names.at("LeftUpLeg"), "l_hip");
  const std::vector<std::string> unmapped = f["unmapped"];
  EXPECT_EQ(unmapped, (std::vector<std::string>{"RightHandEnd", "LeftHandEnd"}));
  EXPECT_EQ(names.at("RightHandEnd"), "x_RightHandEnd");
  // no mixamorig: prefix, and centimetres would make a 0.45 m figure: the unit is inferred
  EXPECT_DOUBLE_EQ(f["scale"].get<double>(), 0.0254);
  EXPECT_NE(r.err.find("units: inches, inferred from the figure's height"), std::string::npos) << r.err;
}

TEST(Bvh2hanimCli, BadInputIsAClearErrorAndWritesNothing) {
  TestFigureOptions o;
  const std::string good = testFigureBvh(o);
  std::string withNan = good;  // the first value of the first row
  withNan.replace(withNan.find('\n', withNan.find("Frame Time:")) + 1, 8, "nan");
  struct Case {
    const char* what;
    std::string text;
    std::string expect;  // in stderr
  };
  std::string deep = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\n";
  for (int i = 1; i <= 1000; ++i) deep += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  const std::vector<Case> cases = {
      {"truncated motion", good.substr(0, good.size() - 40), "[bvh.frames]"},
      {"wrong channel count", replaced(good, "CHANNELS 3", "CHANNELS 2"), "bad.bvh:9:12: error: CHANNELS 2"},
      {"NaN", withNan, "is not a finite number [bvh.number]"},
      {"ten million frames", replaced(good, "Frames: 5", "Frames: 10000000"), "over the limit of 1000000 [limit]"},
      {"deep hierarchy", deep, "bad.bvh:770:1: error: joints nested deeper than 256 [limit]"},
      {"not BVH", "<X3D/>", "bad.bvh:1:1: error: expected HIERARCHY"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    TempDir dir;
    writeText(dir.file("bad.bvh"), c.text);
    const auto start = std::chrono::steady_clock::now();
    const RunResult r = run({kTool, dir.file("bad.bvh"), "-o", dir.file("out")});
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(dir.file("bad.bvh") + ":"), std::string::npos) << r.err;
    EXPECT_TRUE(listDir(dir.file("out")).empty());
  }
}

TEST(Bvh2hanimCli, OutputPolicyDeterminismAndParallelInputs) {
  TempDir dir;
  TestFigureOptions o;
  writeText(dir.file("a.bvh"), testFigureBvh(o));
  o.firstOrder = 3;
  writeText(dir.file("b.bvh"), testFigureBvh(o));
  RunResult r = run({kTool, dir.file("a.bvh"), dir.file("b.bvh"), "-o", dir.file("out"), "-j", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string a = readText(dir.file("out/a.x3d"));
  EXPECT_TRUE(fileExists(dir.file("out/b.x3d")));
  // an existing output is kept without --force
  r = run({kTool, dir.file("a.bvh"), "-o", dir.file("out")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("[io.exists]"), std::string::npos) << r.err;
  r = run({kTool, dir.file("a.bvh"), "-o", dir.file("out"), "--force"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readText(dir.file("out/a.x3d")), a);  // same input, same bytes
  // --name renames the file, the humanoid and the clip
  r = run({kTool, dir.file("a.bvh"), "-o", dir.file("out"), "--name", "Walk"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string walk = readText(dir.file("out/Walk.x3d"));
  EXPECT_NE(walk.find("<TimeSensor DEF='Walk'"), std::string::npos);
  EXPECT_NE(walk.find("DEF='hanim_Walk'"), std::string::npos);
  // usage errors
  EXPECT_EQ(run({kTool, dir.file("a.bvh")}).exitCode, 2);  // no -o
  EXPECT_EQ(run({kTool, dir.file("a.bvh"), "-o", dir.path(), "--units", "ft"}).exitCode, 2);
  EXPECT_EQ(run({kTool, dir.file("missing.bvh"), "-o", dir.file("out")}).exitCode, 2);
  EXPECT_EQ(run({kTool, "--version"}).exitCode, 0);
  const RunResult help = run({kTool, "--help"});
  EXPECT_NE(help.out.find("--map"), std::string::npos);
}

TEST(Bvh2hanimCli, UserMapsAndUnits) {
  TempDir dir;
  TestFigureOptions o;
  writeText(dir.file("fig.bvh"), testFigureBvh(o));
  // the figure's own family: Biovision, centimetres inferred from its 1.75 m
  RunResult r = run({kTool, dir.file("fig.bvh"), "-o", dir.file("auto"), "--report", "json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  nlohmann::json f = nlohmann::json::parse(r.out)["files"][0];
  EXPECT_EQ(f["map"], "biovision");
  EXPECT_DOUBLE_EQ(f["scale"].get<double>(), 0.01);
  EXPECT_NEAR(f["height"].get<double>(), 1.75, 1e-9);  // head top (80 up) to toe (95 down), hand-made
  EXPECT_EQ(namesOf(f).at("Chest"), "vt1");
  EXPECT_EQ(run({kValidate, dir.file("auto/fig.x3d")}).exitCode, 0);
  // a user's map: Chest is vl1, Neck unmapped (x_Neck); --units m
  writeText(dir.file("map.tsv"), "# my rig\nHips\thumanoid_root\r\nChest\tvl1\nLeftHip\tl_hip\n");
  r = run({kTool, dir.file("fig.bvh"), "-o", dir.file("user"), "--map", dir.file("map.tsv"), "--units", "m", "--report",
           "json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  f = nlohmann::json::parse(r.out)["files"][0];
  EXPECT_EQ(namesOf(f).at("Chest"), "vl1");
  EXPECT_EQ(namesOf(f).at("Neck"), "x_Neck");
  EXPECT_EQ(namesOf(f).at("LeftHip"), "l_hip");
  EXPECT_DOUBLE_EQ(f["scale"].get<double>(), 1.0);
  EXPECT_NEAR(f["height"].get<double>(), 175.0, 1e-9);
  // a bad map line: its line, nothing written
  writeText(dir.file("bad.tsv"), "Hips\thumanoid_root\nChest\tchest\n");
  r = run({kTool, dir.file("fig.bvh"), "-o", dir.file("bad"), "--map", dir.file("bad.tsv")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("bad.tsv:2:7: error: 'chest' is not an H-Anim 2.0 joint name [bvh.map]"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fileExists(dir.file("bad/fig.x3d")));
  // names of no family: x_ names, a warning, still a valid humanoid
  std::string odd = testFigureBvh(o);
  for (size_t p = 0; (p = odd.find("JOINT ", p)) != std::string::npos; p += 6) odd.insert(p + 6, "bone_");
  writeText(dir.file("odd.bvh"), odd);
  r = run({kTool, dir.file("odd.bvh"), "-o", dir.file("odd")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("[bvh.map.none]"), std::string::npos) << r.err;
  const RunResult v = run({kValidate, dir.file("odd/odd.x3d")});
  EXPECT_EQ(v.err.find("error:"), std::string::npos) << v.err;
}
