// The hostile-input table (docs/reliability.md) that the CLI tests do not already cover: a real corpus file
// truncated at every 1 KiB boundary, invalid UTF-8, ten million indices, and NaN / inf / 1e308 in
// every kind of numeric field. Each must end with a clear error (FILE:LINE:COL ... [rule]),
// exit status 1, no crash, and no output file.
#include "converters/x3d/scene.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <string>
#include <vector>

using namespace hanim;
using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";

// Runs x3d2ogre on `text`; expects exit 1, `rule` in stderr, and nothing in the output folder.
void expectRefused(const std::string& name, const std::string& text, const std::string& rule) {
  SCOPED_TRACE(name);
  TempDir dir;
  writeText(dir.file(name + ".x3d"), text);
  const RunResult r = run({kTool, dir.file(name + ".x3d"), "-o", dir.file("out")});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find(rule), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(name + ".x3d:"), std::string::npos) << r.err;  // the place is named
  EXPECT_TRUE(listDir(dir.file("out")).empty());
}

std::string figure(const std::string& attrs, const std::string& tail = "") {
  return "<?xml version=\"1.0\"?>\n<X3D version=\"4.0\" profile=\"Full\"><Scene>\n"
         "<HAnimHumanoid name=\"h\" version=\"2.0\">\n"
         "<HAnimJoint DEF=\"hanim_humanoid_root\" name=\"humanoid_root\" containerField=\"skeleton\">\n"
         "<HAnimJoint DEF=\"hanim_l_hip\" name=\"l_hip\" " +
         attrs +
         "/>\n"
         "<HAnimSegment name=\"sacrum\"><Shape><IndexedFaceSet coordIndex=\"0 1 2 -1\"><Coordinate point=\"0 1 0 1 1 0 "
         "0 2 0\"/>"
         "</IndexedFaceSet></Shape></HAnimSegment>\n"
         "</HAnimJoint>\n<HAnimJoint USE=\"hanim_humanoid_root\" containerField=\"joints\"/>"
         "<HAnimJoint USE=\"hanim_l_hip\" containerField=\"joints\"/>\n</HAnimHumanoid>\n" +
         tail + "</Scene></X3D>\n";
}

// A one-joint humanoid whose segment is one IndexedFaceSet over 3 points with this coordIndex.
std::string oneFaceSet(const std::string& coordIndex) {
  return "<?xml version=\"1.0\"?>\n<X3D version=\"4.0\" profile=\"Full\"><Scene>\n<HAnimHumanoid name=\"h\" "
         "version=\"2.0\">\n"
         "<HAnimJoint DEF=\"hanim_humanoid_root\" name=\"humanoid_root\" containerField=\"skeleton\">\n"
         "<HAnimSegment name=\"sacrum\"><Shape><IndexedFaceSet coordIndex=\"" +
         coordIndex +
         "\"><Coordinate point=\"0 1 0 1 1 0 0 2 0\"/></IndexedFaceSet></Shape></HAnimSegment>\n"
         "</HAnimJoint>\n<HAnimJoint USE=\"hanim_humanoid_root\" "
         "containerField=\"joints\"/>\n</HAnimHumanoid>\n</Scene></X3D>\n";
}

std::string animated(const std::string& sensor, const std::string& interpolator) {
  return figure(
      "center=\"0.1 0.9 0\"",
      "<TimeSensor DEF=\"T\" " + sensor + "/>\n<OrientationInterpolator DEF=\"R\" " + interpolator +
          "/>\n<ROUTE fromNode=\"T\" fromField=\"fraction_changed\" toNode=\"R\" toField=\"set_fraction\"/>\n"
          "<ROUTE fromNode=\"R\" fromField=\"value_changed\" toNode=\"hanim_l_hip\" toField=\"set_rotation\"/>\n");
}

}  // namespace

TEST(HostileInput, ACorpusFileTruncatedAtEvery1KiBBoundaryIsAnXmlError) {
  const std::string path = corpusFile("x3d/BoxMan.x3d");
  if (path.empty()) GTEST_SKIP() << "no shared corpus";
  const std::string text = readText(path);
  const size_t end = text.rfind("</X3D>");
  ASSERT_NE(end, std::string::npos);
  size_t cuts = 0;
  for (size_t n = 1024; n < end; n += 1024, ++cuts) {
    SCOPED_TRACE("cut at " + std::to_string(n));
    try {
      x3d::Scene::loadMemory(std::string_view(text).substr(0, n), "BoxMan.x3d");
      ADD_FAILURE() << "a truncated file was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostic.rule, "xml") << e.what();
      EXPECT_GT(e.diagnostic.line, 0);
    }
  }
  EXPECT_EQ(cuts, (end - 1) / 1024);  // 39 cuts for the 40 kB file
  // and through the CLI, at a few of those places
  for (size_t n : {size_t(1024), end / 2, end - 1})
    expectRefused("cut" + std::to_string(n), text.substr(0, n), "[xml]");
}

TEST(HostileInput, InvalidUtf8IsAnXmlError) {
  expectRefused("utf8", figure("center=\"0.1 0.9 0\" description=\"caf\xc3\x28\xff\""), "[xml]");
  expectRefused("utf8tail", figure("center=\"0.1 0.9 0\"") + std::string("<!-- \xfe\xff -->"), "[xml]");
}

TEST(HostileInput, TenMillionIndicesAreRefusedByLibxml2sAttributeLimit) {
  // 10 million indices need a 20 MB attribute: libxml2 (without XML_PARSE_HUGE, which stays off)
  // refuses attribute values over 10,000,000 bytes, with its place. A smaller list whose last
  // index is out of range is a geometry error after the whole list was read (next test).
  std::string index;
  index.reserve(10'000'000 * 2 + 16);
  for (int i = 0; i < 2'500'000; ++i) index += "0 1 2 -1 ";
  index += "0 1 3 -1";
  const std::string text = oneFaceSet(index);
  expectRefused("indices", text, "AttValue length too long [xml]");
}

TEST(HostileInput, TwoMillionIndicesWithTheLastOneOutOfRange) {
  std::string index;
  for (int i = 0; i < 500'000; ++i) index += "0 1 2 -1 ";
  index += "0 1 3 -1";
  const std::string text = oneFaceSet(index);
  expectRefused("indices2m", text, "[x3d.geometry.index]");
}

TEST(HostileInput, NanInfAndHugeNumbersInEveryFieldKind) {
  for (const char* bad : {"nan", "inf", "-inf", "1e308", "1e39"}) {
    const std::string b = bad;
    SCOPED_TRACE(b);
    // SFVec3f (center, translation), SFRotation, SFFloat (scale factor via SFVec3f scale too)
    // every one is an x3d.number error at the field: not a number, or beyond 32-bit floats
    expectRefused("center", figure("center=\"0.1 " + b + " 0\""), "[x3d.number]");
    expectRefused("translation", figure("center=\"0.1 0.9 0\" translation=\"" + b + " 0 0\""), "[x3d.number]");
    expectRefused("rotation", figure("center=\"0.1 0.9 0\" rotation=\"0 1 0 " + b + "\""), "[x3d.number]");
    expectRefused("scale", figure("center=\"0.1 0.9 0\" scale=\"1 " + b + " 1\""), "[x3d.number]");
    // MFVec3f (Coordinate point)
    expectRefused(
        "point",
        figure("center=\"0.1 0.9 0\"").replace(figure("center=\"0.1 0.9 0\"").find("0 2 0"), 5, "0 " + b + " 0"),
        "[x3d.number]");
    // SFTime (cycleInterval), MFFloat (key), MFRotation (keyValue)
    expectRefused("cycle", animated("cycleInterval=\"" + b + "\"", "key=\"0 1\" keyValue=\"1 0 0 0 1 0 0 1\""),
                  "[x3d.number]");
    expectRefused("key", animated("cycleInterval=\"1\"", "key=\"0 " + b + "\" keyValue=\"1 0 0 0 1 0 0 1\""),
                  "[x3d.number]");
    expectRefused("keyvalue", animated("cycleInterval=\"1\"", "key=\"0 1\" keyValue=\"1 0 0 0 1 0 0 " + b + "\""),
                  "[x3d.number]");
  }
}

TEST(HostileInput, NothingOutsideTheInputsFolderIsRead) {
  // Inline url="../../...", an absolute ExternProto URL, a texture through "..", and a symlink in
  // the input's folder that points outside it: each is a warning [x3d.path] and is not read.
  TempDir dir;
  const std::string in = dir.file("in"), out = dir.file("outside");
  ::mkdir(in.c_str(), 0755);
  ::mkdir(out.c_str(), 0755);
  const std::string part =
      "<?xml version=\"1.0\"?>\n<X3D version=\"4.0\" profile=\"Full\"><Scene><Shape "
      "DEF=\"Secret\"><Box/></Shape></Scene></X3D>\n";
  writeText(out + "/part.x3d", part);
  writeText(
      out + "/proto.x3d",
      "<?xml version=\"1.0\"?>\n<X3D version=\"4.0\"><Scene><ProtoDeclare name=\"J\"><ProtoBody><Group/></ProtoBody>"
      "</ProtoDeclare></Scene></X3D>\n");
  writeText(out + "/skin.png", "not really a png");
  ASSERT_EQ(::symlink((out + "/part.x3d").c_str(), (in + "/link.x3d").c_str()), 0);
  const std::string text =
      "<?xml version=\"1.0\"?>\n<X3D version=\"4.0\" profile=\"Full\"><Scene>\n"
      "<ExternProtoDeclare name=\"J\" url='\"" +
      out +
      "/proto.x3d#J\"'/>\n"
      "<Inline url='\"../outside/part.x3d\"'/>\n<Inline url='\"link.x3d\"'/>\n<ProtoInstance name=\"J\"/>\n"
      "<HAnimHumanoid name=\"h\" version=\"2.0\">\n"
      "<HAnimJoint DEF=\"hanim_humanoid_root\" name=\"humanoid_root\" containerField=\"skeleton\">\n"
      "<HAnimSegment name=\"sacrum\"><Shape><Appearance><Material/><ImageTexture "
      "url='\"../outside/skin.png\"'/></Appearance>"
      "<IndexedFaceSet coordIndex=\"0 1 2 -1\"><Coordinate point=\"0 1 0 1 1 0 0 2 "
      "0\"/></IndexedFaceSet></Shape></HAnimSegment>\n"
      "</HAnimJoint>\n<HAnimJoint USE=\"hanim_humanoid_root\" "
      "containerField=\"joints\"/>\n</HAnimHumanoid>\n</Scene></X3D>\n";
  writeText(in + "/fig.x3d", text);
  const RunResult r = run({kTool, in + "/fig.x3d", "-o", dir.file("o")});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("fig.x3d:3:1: warning: ExternProtoDeclare 'J': '" + out + "/proto.x3d' lies outside"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("fig.x3d:4:1: warning: Inline '" + in + "/../outside/part.x3d' lies outside"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("fig.x3d:5:1: warning: Inline '" + in + "/link.x3d' lies outside"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ImageTexture '../outside/skin.png' lies outside the input's folder"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("Secret"), std::string::npos);
  EXPECT_EQ(readText(dir.file("o/fig.material")).find("texture "), std::string::npos);  // no texture unit
  // Inside the folder the same Inline is read.
  writeText(in + "/sub.x3d", part);
  const auto scene = x3d::Scene::load(in + "/fig.x3d");
  x3d::LoadOptions wide;
  wide.confineTo = dir.path();  // the caller may widen the sandbox
  const auto wider = x3d::Scene::load(in + "/fig.x3d", wide);
  size_t inlinedNarrow = 0, inlinedWide = 0;
  for (const x3d::Node* n : scene->allNodes()) inlinedNarrow += n->def == "Secret";
  for (const x3d::Node* n : wider->allNodes()) inlinedWide += n->def == "Secret";
  EXPECT_EQ(inlinedNarrow, 0u);
  EXPECT_EQ(inlinedWide, 2u);  // ../outside/part.x3d and the symlink to it
}
