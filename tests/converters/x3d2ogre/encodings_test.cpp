// One humanoid, two encodings: every XML humanoid of ../shared/corpus/x3d, translated to ClassicVRML
// by tovrmlx3d (view3dscene's converter, an independent reader and writer), converts to the same
// bones, clips, poses and vertices as the XML file itself, compared number by number. The VRML
// files of the corpus convert, or say what they lack.
//
// What tovrmlx3d changes and the comparison allows (docs/x3d2ogre.md "Input"): it writes every
// float as the double nearest the float it read (0.824 -> 0.82400000095367432), so values agree to
// float precision (1e-5 here, in metres and quaternion components), not bit for bit; it renames an
// ExternProto url's .x3d to .wrl (the test translates that file to the new name too); it drops
// fields it does not know (HAnimHumanoid.loa), which no conversion result depends on; it does not
// know the X3D 4 node HAnimMotion and drops it (KoreanCharacterMotionAnnexD01Jin: its clip is not
// compared); it moves a Shape written with containerField='skin' inside an HAnimSegment into the
// segment's children (WinterAndSpringTest: that Shape's missing texture is warned about once more).
#include "converters/x3d2ogre/conversion.h"
#include "tests/converters/support/model_compare.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::test;

namespace {

bool haveTovrmlx3d() { return run({"sh", "-c", "command -v tovrmlx3d"}).exitCode == 0; }

/// `tovrmlx3d IN --encoding E` into OUT; the translator's warnings are its own business.
void translate(const std::string& in, const std::string& encoding, const std::string& out) {
  const RunResult r = run({"tovrmlx3d", in, "--encoding", encoding});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  writeText(out, r.out);
}

const char* const kCorpus[] = {
    "BoxMan",
    "DiamondManLOA0",
    "DiamondManLOA1",
    "HAnim1SpecificationLOA3Animation",
    "HAnim2SpecificationLOA3Invisible",
    "HAnimModelHandRight",
    "JinLOA4",
    "JoeHAnimKick1a",
    "JoeKick",
    "JohnJoint",
    "KoreanCharacter09Ru",
    "KoreanCharacterMotionAnnexD01Jin",
    "WinterAndSpringTest",
};

class Encodings : public ::testing::TestWithParam<const char*> {};

TEST_P(Encodings, ClassicVrmlTranslationConvertsToTheSameModel) {
  const std::string name = GetParam();
  const std::string xml = corpusFile("x3d/" + name + ".x3d");
  if (xml.empty()) GTEST_SKIP() << "corpus not available";
  if (!haveTovrmlx3d()) GTEST_SKIP() << "tovrmlx3d not installed (scripts/install-deps.sh: view3dscene)";
  TempDir dir;
  const std::string classic = dir.file(name + ".x3dv");
  translate(xml, "classic", classic);
  // What the files reference, next to the translation: BoxMan's animation ExternProto (named
  // .wrl by tovrmlx3d) and JoeHAnimKick1a's Inline (a ClassicVRML file of the corpus).
  if (name == "BoxMan")
    translate(corpusFile("x3d/LOA1_WalkAnimation.x3d"), "classic", dir.file("LOA1_WalkAnimation.wrl"));
  if (name == "JoeHAnimKick1a")
    writeText(dir.file("JointCoordinateAxes.x3dv"), readText(corpusFile("x3d/JointCoordinateAxes.x3dv")));
  x3d::ConvertOptions options;
  Diagnostics dx, dv;
  const x3d::Conversion a = x3d::convertX3d(xml, options, dx);
  const x3d::Conversion b = x3d::convertX3d(classic, options, dv);
  EXPECT_FALSE(dv.hasErrors()) << dv.format();
  const bool motionDropped = name == "KoreanCharacterMotionAnnexD01Jin";
  expectSameModel(a, b, 1e-5, !motionDropped);
  // The same findings, at places in each file (counted by rule: the lines differ), but for what
  // tovrmlx3d changes.
  auto expected = ruleCounts(dx);
  if (motionDropped) expected.erase("hanim.motion"), expected["clip.none"] += 1;
  if (name == "WinterAndSpringTest") expected["mesh.texture"] += 1;
  EXPECT_EQ(expected, ruleCounts(dv)) << "XML:\n" << dx.format() << "ClassicVRML:\n" << dv.format();
}

INSTANTIATE_TEST_SUITE_P(Corpus, Encodings, ::testing::ValuesIn(kCorpus),
                         [](const ::testing::TestParamInfo<const char*>& i) { return std::string(i.param); });

}  // namespace

// The robot of the corpus (choreonoid SR1, VRML97 on modified H-Anim 1.1 prototypes, joints
// without names, offsets in translation) converts: each bone is named unnamed_DEF from its joint's
// DEF, with a warning per joint, and the bind positions are the translations.
TEST(VrmlCorpus, ChoreonoidRobotConvertsWithItsDefsInBoneNames) {
  const std::string wrl = corpusFile("x3d/choreonoid_SR1.wrl");
  if (wrl.empty()) GTEST_SKIP() << "corpus not available";
  Diagnostics d;
  const x3d::Conversion c = x3d::convertX3d(wrl, {}, d);
  EXPECT_FALSE(d.hasErrors()) << d.format();
  ASSERT_EQ(c.skeleton.skeleton.bones.size(), 30u);  // the file's 30 "DEF name Joint {"
  EXPECT_EQ(c.skeleton.skeleton.bones[0].name, "unnamed_WAIST");
  // WAIST: translation 0 0 0.7135 (line 174); WAIST_P under it: 0 0 0.176 (line 201).
  EXPECT_NEAR(c.skeleton.skeleton.bones[0].bind.translation.z, 0.7135f, 1e-6f);
  EXPECT_EQ(c.skeleton.skeleton.bones[1].name, "unnamed_WAIST_P");
  EXPECT_NEAR(c.skeleton.skeleton.bones[1].bind.translation.z, 0.176f, 1e-6f);
  size_t unnamed = 0;
  for (const Diagnostic& x : d.items) unnamed += x.rule == "name.missing";
  EXPECT_EQ(unnamed, c.skeleton.skeleton.bones.size());
  EXPECT_GT(c.summary.vertices, 0u);
}

// JointCoordinateAxes.x3dv (ClassicVRML, X3D 4) is read; it holds no humanoid, which is said.
TEST(VrmlCorpus, ClassicVrmlWithoutHumanoidSaysSo) {
  const std::string f = corpusFile("x3d/JointCoordinateAxes.x3dv");
  if (f.empty()) GTEST_SKIP() << "corpus not available";
  Diagnostics d;
  try {
    x3d::convertX3d(f, {}, d);
    ADD_FAILURE() << "converted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.rule, "humanoid.missing") << e.what();
  }
}
