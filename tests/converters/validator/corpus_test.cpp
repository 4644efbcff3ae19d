// hanim-validate on the real-world corpus (../shared/corpus, README quirks): the clean files give
// no errors or warnings, and each known defect is found with its rule id at the right place. The
// expected lines are found by searching the file text, not taken from the validator.
#include "tests/converters/validator/test_util.h"

using namespace hanim;
using namespace hanim::test;

namespace {

struct Corpus {
  std::string path, text;
  validate::FileReport report;
};

Corpus load(const std::string& name) {
  Corpus c;
  c.path = corpusFile("x3d/" + name);
  if (c.path.empty()) return c;
  c.text = readText(c.path);
  c.report = validate::validateFile(c.path);
  return c;
}

#define LOAD_OR_SKIP(var, name) \
  Corpus var = load(name);      \
  if (var.path.empty()) GTEST_SKIP() << "corpus not available: " << name

}  // namespace

TEST(ValidatorCorpus, CleanSpecificationSkeletonHasNoErrorsOrWarnings) {
  LOAD_OR_SKIP(c, "HAnim2SpecificationLOA3Invisible.x3d");
  ASSERT_EQ(c.report.humanoids.size(), 1u);
  const auto& h = c.report.humanoids[0];
  EXPECT_EQ(countSeverity(c.report, Severity::Error), 0u) << dump(c.report);
  EXPECT_EQ(countSeverity(c.report, Severity::Warning), 0u) << dump(c.report);
  // loa='3' declared; 94 HAnimJoint elements without USE (188 HAnimJoint tags, half are USEs).
  EXPECT_EQ(h.declaredLoa, 3);
  EXPECT_EQ(h.completeLoa, 3);
  EXPECT_EQ(h.joints, 94);
  EXPECT_EQ(h.humanoid, std::string("humanoid"));
  EXPECT_EQ(h.version, std::string("2.0"));
}

TEST(ValidatorCorpus, CleanLoa4SkeletonHasNoErrorsOrWarnings) {
  LOAD_OR_SKIP(c, "JohnJoint.x3d");
  EXPECT_EQ(countSeverity(c.report, Severity::Error), 0u) << dump(c.report);
  EXPECT_EQ(countSeverity(c.report, Severity::Warning), 0u) << dump(c.report);
  // all 146 joints, no loa attribute: the note says the complete LOA is 4
  EXPECT_EQ(c.report.humanoids[0].joints, 146);
  EXPECT_EQ(c.report.humanoids[0].completeLoa, 4);
  EXPECT_FALSE(c.report.humanoids[0].declaredLoa.has_value());
  EXPECT_EQ(withRule(c.report, "loa.undeclared").size(), 1u);
}

TEST(ValidatorCorpus, WinterAndSpringRightLegNamedLeft) {
  LOAD_OR_SKIP(c, "WinterAndSpringTest.x3d");
  // README: right-side joints carry left names (duplicates l_hip, l_knee, l_talocrural). Their DEFs
  // say r_*: the side swap is reported there.
  for (const char* def : {"OldMan_r_hip", "OldMan_r_knee", "OldMan_r_talocrural"}) {
    const int line = lineOf(c.text, std::string("DEF='") + def + "'");
    ASSERT_GT(line, 0);
    EXPECT_TRUE(hasAt(c.report, "name.duplicate", line)) << def << "\n" << dump(c.report);
    EXPECT_TRUE(hasAt(c.report, "name.side", line)) << def;
  }
  EXPECT_EQ(withRule(c.report, "name.duplicate").size(), 3u);
  for (const Diagnostic& d : withRule(c.report, "name.side")) EXPECT_EQ(d.suggestion.substr(0, 2), "r_");
}

TEST(ValidatorCorpus, JoeKickNameCarriedByTheWrongJointAndElbowWeights) {
  LOAD_OR_SKIP(c, "JoeKick.x3d");
  // README: l_sternoclavicular is named l_acromioclavicular and the real one has no name.
  const int real = lineOf(c.text, "DEF='Joe_l_acromioclavicular'");
  const int wrong = lineOf(c.text, "DEF='Joe_l_sternoclavicular'");
  ASSERT_GT(real, 0);
  ASSERT_GT(wrong, 0);
  auto missing = withRule(c.report, "name.missing");
  ASSERT_EQ(missing.size(), 1u) << dump(c.report);
  EXPECT_EQ(missing[0].line, real);
  EXPECT_EQ(missing[0].suggestion, "l_acromioclavicular");
  auto other = withRule(c.report, "def.other-joint");
  ASSERT_EQ(other.size(), 1u);
  EXPECT_EQ(other[0].line, wrong);
  EXPECT_EQ(other[0].suggestion, "l_sternoclavicular");
  // l_elbow: 12 skinCoordIndex values vs 15 skinCoordWeight values (counted in the file).
  auto mismatch = withRule(c.report, "skin.count-mismatch");
  ASSERT_EQ(mismatch.size(), 1u);
  EXPECT_EQ(mismatch[0].line, lineOf(c.text, "DEF='Joe_l_elbow'"));
  EXPECT_NE(mismatch[0].message.find("12 skinCoordIndex values but 15 skinCoordWeight"), std::string::npos);
}

TEST(ValidatorCorpus, KoreanCharacterHipsUnderTheRoot) {
  LOAD_OR_SKIP(c, "KoreanCharacter09Ru.x3d");
  for (const char* hip : {"l_hip", "r_hip"}) {
    bool found = false;
    for (const Diagnostic& d : withRule(c.report, "hierarchy.parent"))
      if (d.message.rfind(std::string("'") + hip + "' is a child of 'humanoid_root'", 0) == 0) {
        found = true;
        EXPECT_EQ(d.suggestion, "sacroiliac");
        EXPECT_EQ(d.severity, Severity::Error);
      }
    EXPECT_TRUE(found) << hip << "\n" << dump(c.report);
  }
}

TEST(ValidatorCorpus, JinUsesANonStandardToeJoint) {
  LOAD_OR_SKIP(c, "JinLOA4.x3d");
  const int line = lineOf(c.text, "name='l_tarsal_distal_interphalangeal_1'");
  ASSERT_GT(line, 0);
  bool found = false;
  for (const Diagnostic& d : withRule(c.report, "name.nonstandard"))
    if (d.line == line) {
      found = true;
      // 2.0 names the big toe's last joint l_tarsal_interphalangeal_1 (hanim.md §1.1, LOA4 list)
      EXPECT_EQ(d.suggestion, "l_tarsal_interphalangeal_1");
    }
  EXPECT_TRUE(found) << dump(c.report);
  // and so LOA 4 is incomplete: that joint is reported missing
  auto inc = withRule(c.report, "loa.incomplete");
  ASSERT_EQ(inc.size(), 1u);
  EXPECT_NE(inc[0].message.find("l_tarsal_interphalangeal_1"), std::string::npos);
  // the humanoid's scale 0.0225 makes the centimetre-sized centres metres: no height warning
  EXPECT_TRUE(withRule(c.report, "pose.height").empty()) << dump(c.report);
}

TEST(ValidatorCorpus, JoeHAnimKickRestRotationsAndOldNames) {
  LOAD_OR_SKIP(c, "JoeHAnimKick1a.x3d");
  // README: 14 joints have non-identity rest rotations (also counted with a script over the file).
  EXPECT_EQ(withRule(c.report, "pose.rotation").size(), 14u) << dump(c.report);
  bool root = false;
  for (const Diagnostic& d : withRule(c.report, "name.alias")) root |= d.suggestion == "humanoid_root";
  EXPECT_TRUE(root) << "HumanoidRoot -> humanoid_root";
  EXPECT_EQ(withRule(c.report, "version.value").size(), 1u) << "version=''";
  // the root's translation is allowed (R3.3 exempts nothing else): no pose.translation at all
  EXPECT_TRUE(withRule(c.report, "pose.translation").empty());
}

TEST(ValidatorCorpus, HAnim1NamesGetTheir20Names) {
  LOAD_OR_SKIP(c, "HAnim1SpecificationLOA3Animation.x3d");
  // README: 48 of 94 names are 1.x names.
  auto alias = withRule(c.report, "name.alias");
  EXPECT_EQ(alias.size(), 48u);
  const int ankle = lineOf(c.text, "<HAnimJoint DEF='hanim_l_ankle'");  // not the comment at 274
  bool found = false;
  for (const Diagnostic& d : alias)
    if (d.line == ankle) {
      found = true;
      EXPECT_EQ(d.suggestion, "l_talocrural");
    }
  EXPECT_TRUE(found);
  EXPECT_EQ(countSeverity(c.report, Severity::Error), 0u) << dump(c.report);
  EXPECT_EQ(c.report.humanoids[0].completeLoa, 3) << "aliases count for the LOA";
}

TEST(ValidatorCorpus, FileWithoutHumanoid) {
  LOAD_OR_SKIP(c, "LOA1_WalkAnimation.x3d");
  EXPECT_EQ(withRule(c.report, "humanoid.missing").size(), 1u);
}
