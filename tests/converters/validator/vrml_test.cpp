// hanim-validate on ClassicVRML and VRML97: findings at their line and column in the VRML text,
// --fix writing the same encoding back with only the fixed bytes changed (gzip in, gzip out), names
// with a DEF-style prefix recognised in both encodings, and the older files' offsets in translation.
#include "converters/validator/fix.h"
#include "converters/x3d/scene_input.h"
#include "tests/converters/validator/test_util.h"

using namespace hanim;
using namespace hanim::test;

namespace {

std::string tool() { return std::string(HANIM_BINARY_DIR) + "/converters/hanim-validate"; }

// Line 2 .. 8; column counts below are of these lines.
const std::string kFigure = R"(#X3D V4.0 utf8
COMPONENT HAnim:1
DEF hanim_fig HAnimHumanoid { name "fig" version "2.0"
  skeleton DEF hanim_humanoid_root HAnimJoint { name "humanoid_root" center 0 0.9 0
    children [
      DEF hanim_l_ankle HAnimJoint { name "l_ankle" center 0.1 0.1 0 }  # a 1.x name
      DEF hanim_r_ankle HAnimJoint {
        name "r_ankle" center -0.1 0.1 0 }
    ]
  }
}
)";

}  // namespace

TEST(ValidatorVrml, FindingsAreAtTheirPlaceInTheVrmlText) {
  const validate::FileReport r = validateText(kFigure, "fig.x3dv");
  const auto alias = withRule(r, "name.alias");
  ASSERT_EQ(alias.size(), 2u);
  // `DEF hanim_l_ankle HAnimJoint` starts line 6 at column 7; the r_ankle node at line 7, column 7.
  EXPECT_EQ(alias[0].line, 6);
  EXPECT_EQ(alias[0].column, 7);
  EXPECT_EQ(alias[0].file, "fig.x3dv");
  EXPECT_EQ(alias[1].line, 7);
  EXPECT_EQ(alias[1].column, 7);
  // The same file in the XML encoding gives the same findings.
  const std::string xml = R"(<X3D version='4.0'><head><component name='HAnim' level='1'/></head><Scene>
<HAnimHumanoid DEF='hanim_fig' name='fig' version='2.0'>
<HAnimJoint DEF='hanim_humanoid_root' containerField='skeleton' name='humanoid_root' center='0 0.9 0'>
<HAnimJoint DEF='hanim_l_ankle' name='l_ankle' center='0.1 0.1 0'/>
<HAnimJoint DEF='hanim_r_ankle' name='r_ankle' center='-0.1 0.1 0'/>
</HAnimJoint></HAnimHumanoid></Scene></X3D>)";
  const validate::FileReport x = validateText(xml, "fig.x3d");
  std::vector<std::string> a, b;
  for (const Diagnostic& d : allDiagnostics(r)) a.push_back(d.rule + ": " + d.message);
  for (const Diagnostic& d : allDiagnostics(x)) b.push_back(d.rule + ": " + d.message);
  EXPECT_EQ(a, b);
}

TEST(ValidatorVrml, TheCliPrintsVrmlLinesAndASyntaxErrorItsOwn) {
  TempDir t;
  writeText(t.file("fig.wrl"), kFigure);
  RunResult r = run({tool(), t.file("fig.wrl")});
  EXPECT_EQ(r.exitCode, 0) << r.err;  // aliases are warnings
  EXPECT_NE(r.err.find(t.file("fig.wrl") + ":6:7: warning: 'l_ankle' is the H-Anim 1.x name"), std::string::npos)
      << r.err;
  writeText(t.file("broken.wrl"), "#VRML V2.0 utf8\nTransform {\n  translation 0 0 0\n  children [ Shape { } \n}\n");
  r = run({tool(), t.file("broken.wrl")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(t.file("broken.wrl") + ":5:1: error: VRML: expected a node or ']' in field children"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("[vrml]"), std::string::npos);
  writeText(t.file("model.glb"), std::string("glTF\x02\0\0\0", 8));
  r = run({tool(), t.file("model.glb")});
  EXPECT_NE(r.err.find("not an X3D or VRML file (looks like binary glTF (.glb))"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[format]"), std::string::npos);
}

// --fix on VRML: the aliases become their 2.0 names (the strings' insides), nothing else moves;
// the output is VRML that validates without those warnings.
TEST(ValidatorVrml, FixWritesTheSameEncodingBytePreserving) {
  TempDir t;
  writeText(t.file("fig.x3dv"), kFigure);
  const RunResult r = run({tool(), t.file("fig.x3dv"), "--fix", "-o", t.file("fixed.x3dv")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string fixed = readText(t.file("fixed.x3dv"));
  std::string expected = replaceOnce(kFigure, "name \"l_ankle\"", "name \"l_talocrural\"");
  expected = replaceOnce(expected, "name \"r_ankle\"", "name \"r_talocrural\"");
  expected = replaceOnce(expected, "DEF hanim_l_ankle", "DEF hanim_l_talocrural");
  expected = replaceOnce(expected, "DEF hanim_r_ankle", "DEF hanim_r_talocrural");
  EXPECT_EQ(fixed, expected);
  const validate::FileReport again = validateText(fixed, "fixed.x3dv");
  EXPECT_TRUE(withRule(again, "name.alias").empty());
  // gzip in, gzip out.
  writeText(t.file("fig.x3dv.gz"), x3d::gzip(kFigure));
  const RunResult z = run({tool(), t.file("fig.x3dv.gz"), "--fix", "-o", t.file("fixed.x3dv.gz")});
  ASSERT_EQ(z.exitCode, 0) << z.err;
  const std::string zipped = readText(t.file("fixed.x3dv.gz"));
  ASSERT_TRUE(x3d::isGzip(zipped));
  EXPECT_EQ(x3d::gunzip(zipped, "fixed.x3dv.gz", 1 << 20), expected);
}

// The fix also renames the USE and ROUTE names of a DEF it changes, in VRML syntax, and a 1.1
// ProtoInstance's name string.
TEST(ValidatorVrml, FixFollowsUsesRoutesAndProtoInstanceNames) {
  const std::string text = R"(#VRML V2.0 utf8
PROTO Joint [ exposedField SFString name "" exposedField SFVec3f center 0 0 0 exposedField MFNode children [ ] ]
{ Transform { center IS center children IS children } }
PROTO Humanoid [ exposedField SFString name "" exposedField SFString version "1.1"
  exposedField MFNode humanoidBody [ ] exposedField MFNode joints [ ] ]
{ Group { children IS humanoidBody } }
DEF H Humanoid { name "h"
  humanoidBody DEF hanim_HumanoidRoot Joint { name "HumanoidRoot" center 0 1 0
    children DEF hanim_l_ankle Joint { name "l_ankle" center 0.1 0.1 0 } }
  joints [ USE hanim_HumanoidRoot USE hanim_l_ankle ] }
DEF O OrientationInterpolator { key [ 0 1 ] keyValue [ 1 0 0 0 1 0 0 1 ] }
ROUTE O.value_changed TO hanim_l_ankle.set_rotation
)";
  auto scene = x3d::Scene::loadMemory(text, "h.wrl");
  const validate::FixResult f = validate::fixScene(*scene);
  std::string expected = replaceOnce(text, "name \"HumanoidRoot\"", "name \"humanoid_root\"");
  expected = replaceOnce(expected, "name \"l_ankle\"", "name \"l_talocrural\"");
  expected = replaceOnce(expected, "DEF hanim_HumanoidRoot", "DEF hanim_humanoid_root");
  expected = replaceOnce(expected, "USE hanim_HumanoidRoot", "USE hanim_humanoid_root");
  expected = replaceOnce(expected, "DEF hanim_l_ankle", "DEF hanim_l_talocrural");
  expected = replaceOnce(expected, "USE hanim_l_ankle", "USE hanim_l_talocrural");
  expected = replaceOnce(expected, "TO hanim_l_ankle.", "TO hanim_l_talocrural.");
  EXPECT_EQ(f.text, expected);
  EXPECT_EQ(f.renamed, 2);
  EXPECT_EQ(f.redefined, 2);
  EXPECT_NO_THROW(x3d::Scene::loadMemory(f.text, "fixed.wrl"));
}

// sarge_HumanoidRoot (the DEF convention written into the name) is the standard joint, in both
// encodings, with a warning that suggests the plain name; --fix renames it.
TEST(ValidatorVrml, PrefixedNamesInBothEncodings) {
  const std::string vrml = R"(#X3D V4.0 utf8
DEF H HAnimHumanoid { name "sarge" version "2.0"
  skeleton DEF sarge_HumanoidRoot HAnimJoint { name "sarge_HumanoidRoot" center 0 1 0
    children DEF sarge_l_hip HAnimJoint { name "hanim_l_hip" center 0.1 0.9 0 } } }
)";
  const std::string xml = R"(<X3D version='4.0'><Scene><HAnimHumanoid DEF='H' name='sarge' version='2.0'>
<HAnimJoint DEF='sarge_HumanoidRoot' containerField='skeleton' name='sarge_HumanoidRoot' center='0 1 0'>
<HAnimJoint DEF='sarge_l_hip' name='hanim_l_hip' center='0.1 0.9 0'/></HAnimJoint></HAnimHumanoid></Scene></X3D>)";
  for (const auto& [text, name] : {std::pair{vrml, "s.x3dv"}, std::pair{xml, "s.x3d"}}) {
    SCOPED_TRACE(name);
    const validate::FileReport r = validateText(text, name);
    const auto p = withRule(r, "name.prefix");
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[0].suggestion, "HumanoidRoot");
    EXPECT_NE(p[0].message.find("it is taken as 'humanoid_root'"), std::string::npos) << p[0].message;
    EXPECT_EQ(p[0].line, name == std::string("s.x3dv") ? 3 : 2);
    EXPECT_EQ(p[1].suggestion, "l_hip");
    EXPECT_TRUE(withRule(r, "name.nonstandard").empty());
    EXPECT_TRUE(withRule(r, "hierarchy.root").empty());  // the root is humanoid_root
    auto scene = x3d::Scene::loadMemory(text, name);
    const validate::FixResult f = validate::fixScene(*scene);
    EXPECT_EQ(f.renamed, 2);
    EXPECT_NE(f.text.find("humanoid_root"), std::string::npos);
  }
}

// Offsets in translation and no center (older files): one finding per joint, not also a missing
// center; the position of the joint is where browsers draw it.
TEST(ValidatorVrml, OffsetsInTranslationAreOneFinding) {
  const validate::FileReport r = validateText(R"(#X3D V4.0 utf8
DEF H HAnimHumanoid { name "h" version "2.0"
  skeleton DEF hanim_humanoid_root HAnimJoint { name "humanoid_root" translation 0 1 0
    children DEF hanim_sacroiliac HAnimJoint { name "sacroiliac" translation 0 0.05 0 } } }
)",
                                              "t.x3dv");
  const auto t = withRule(r, "pose.translation");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NE(t[0].message.find("instead of center"), std::string::npos) << t[0].message;
  EXPECT_EQ(t[0].line, 4);
  for (const Diagnostic& d : withRule(r, "pose.center")) EXPECT_EQ(d.message.find("sacroiliac"), std::string::npos);
}
