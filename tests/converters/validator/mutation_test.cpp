// Mutation tests: one defect at a time is written into a clean file (the H-Anim 2.0 LOA-3
// specification skeleton from the corpus, plus a small skin and an animation added here), and
// hanim-validate must report it with its rule id on the mutated element's line, while the
// unmutated text gives no errors and no warnings. Expected lines come from searching the text.
#include "converters/validator/fix.h"

#include "tests/converters/validator/test_util.h"

#include <cstdio>
#include <regex>

using namespace hanim;
using namespace hanim::test;

namespace {

// A 4-vertex skin on l_hip / l_knee / l_talocrural whose weights sum to 1 per vertex:
// v0 = 1 (hip), v1 = 1 (hip), v2 = 0.5 (knee) + 0.5 (ankle), v3 = 1 (knee).
const char* kSkinCoord =
    "<Coordinate DEF='hanim_skin_points' containerField='skinCoord' point='0.1 0.9 0 0.1 0.7 0 0.1 0.3 0 0.1 0.5 0'/>";
const char* kAnimation =
    "<TimeSensor DEF='Clock' cycleInterval='2' loop='true'/>\n"
    "<OrientationInterpolator DEF='AnkleTurn' key='0 1' keyValue='1 0 0 0 1 0 0 0.5'/>\n"
    "<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='AnkleTurn' toField='set_fraction'/>\n"
    "<ROUTE fromNode='AnkleTurn' fromField='value_changed' toNode='hanim_l_talocrural' toField='set_rotation'/>\n";

class ValidatorMutation : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = corpusFile("x3d/HAnim2SpecificationLOA3Invisible.x3d");
    if (path.empty()) GTEST_SKIP() << "corpus not available";
    clean_ = readText(path);
    clean_ = replaceOnce(clean_, "<HAnimJoint DEF='hanim_humanoid_root'",
                         std::string(kSkinCoord) + "\n      <HAnimJoint DEF='hanim_humanoid_root'");
    clean_ = replaceOnce(clean_, "name='l_hip'>", "name='l_hip' skinCoordIndex='0 1' skinCoordWeight='1 1'>");
    clean_ = replaceOnce(clean_, "name='l_knee'>", "name='l_knee' skinCoordIndex='2 3' skinCoordWeight='0.5 1'>");
    clean_ =
        replaceOnce(clean_, "name='l_talocrural'>", "name='l_talocrural' skinCoordIndex='2' skinCoordWeight='0.5'>");
    clean_ = replaceOnce(clean_, "</Scene>", std::string(kAnimation) + "</Scene>");
  }
  std::string clean_;
};

/// Every center='x y z' and translation='x y z' scaled by k (the figure in other units).
std::string scaleCoordinates(const std::string& text, double k) {
  static const std::regex re("(center|translation)='([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+)'");
  std::string out;
  auto begin = std::sregex_iterator(text.begin(), text.end(), re);
  size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out += text.substr(last, m.position(0) - last);
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s='%.9g %.9g %.9g'", m[1].str().c_str(), std::stod(m[2]) * k, std::stod(m[3]) * k,
                  std::stod(m[4]) * k);
    out += buf;
    last = m.position(0) + m.length(0);
  }
  return out + text.substr(last);
}

}  // namespace

TEST_F(ValidatorMutation, UnmutatedFileIsClean) {
  const auto r = validateText(clean_);
  EXPECT_EQ(countSeverity(r, Severity::Error), 0u) << dump(r);
  EXPECT_EQ(countSeverity(r, Severity::Warning), 0u) << dump(r);
}

TEST_F(ValidatorMutation, TypoInAJointName) {
  const std::string m = replaceOnce(clean_, "name='l_elbow'", "name='l_elbw'");
  const int line = lineOf(m, "name='l_elbw'");
  const auto r = validateText(m);
  auto d = withRule(r, "name.nonstandard");
  ASSERT_EQ(d.size(), 1u) << dump(r);
  EXPECT_EQ(d[0].line, line);
  EXPECT_EQ(d[0].suggestion, "l_elbow");  // one deleted letter from the (now unused) standard name
  // it also sits between l_shoulder and l_radiocarpal (R3.5), and its DEF names l_elbow
  EXPECT_TRUE(hasAt(r, "hierarchy.inserted", line));
  EXPECT_TRUE(hasAt(r, "def.other-joint", line));
}

TEST_F(ValidatorMutation, JointInsertedBetweenElbowAndWrist) {
  // Wrap l_radiocarpal (and its subtree) in a new x_ joint; find its end tag by counting nesting.
  const std::string open = "<HAnimJoint DEF='hanim_l_radiocarpal'";
  const size_t start = clean_.find(open);
  ASSERT_NE(start, std::string::npos);
  size_t p = start, depth = 0, end = std::string::npos;
  while (end == std::string::npos) {
    const size_t o = clean_.find("<HAnimJoint", p), c = clean_.find("</HAnimJoint>", p);
    ASSERT_NE(c, std::string::npos);
    if (o != std::string::npos && o < c) {
      const size_t gt = clean_.find('>', o);
      if (clean_[gt - 1] != '/') ++depth;
      p = gt + 1;
    } else {
      if (--depth == 0) end = c + std::string("</HAnimJoint>").size();
      p = c + 1;
    }
  }
  std::string m = clean_;
  m.insert(end, "</HAnimJoint>");
  m.insert(start, "<HAnimJoint DEF='hanim_x_twist' center='0.2 1.0 -0.06' name='x_twist'>\n");
  const auto r = validateText(m);
  auto d = withRule(r, "hierarchy.inserted");
  ASSERT_EQ(d.size(), 1u) << dump(r);
  EXPECT_EQ(d[0].line, lineOf(m, "name='x_twist'"));
  EXPECT_EQ(d[0].severity, Severity::Error);
  EXPECT_TRUE(withRule(r, "name.nonstandard").empty()) << "x_ marks it non-standard on purpose";
  EXPECT_TRUE(withRule(r, "hierarchy.parent").empty());
}

TEST_F(ValidatorMutation, NonStandardLeafBelowAStandardJointIsFine) {
  // R3.5: new joints may hang below standard ones (hair, nails).
  const std::string m = replaceOnce(clean_, "<HAnimSegment DEF='hanim_skull' name='skull'>",
                                    "<HAnimJoint DEF='hanim_x_ponytail' center='0 1.7 -0.1' name='x_ponytail'/>\n"
                                    "<HAnimSegment DEF='hanim_skull' name='skull'>");
  const auto r = validateText(m);
  EXPECT_EQ(countSeverity(r, Severity::Error), 0u) << dump(r);
  EXPECT_TRUE(withRule(r, "hierarchy.inserted").empty());
  // it is only missing from the joints list
  EXPECT_EQ(withRule(r, "joints.missing").size(), 1u);
}

TEST_F(ValidatorMutation, MirroredCenter) {
  const std::string m = replaceOnce(clean_, "center='0.2014 1.1357 -0.0682' name='l_elbow'",
                                    "center='-0.2014 1.1357 -0.0682' name='l_elbow'");
  const int line = lineOf(m, "name='l_elbow'");
  const auto r = validateText(m);
  EXPECT_TRUE(hasAt(r, "pose.side", line)) << dump(r);
  // r_elbow is at x = -0.2014 as well: |x_l + x_r| = 0.4028 > 2.5% of the height
  EXPECT_TRUE(hasAt(r, "pose.symmetry", line));
}

TEST_F(ValidatorMutation, CenterBelowGround) {
  const std::string m = replaceOnce(clean_, "center='0.1101 0.0656 -0.0736' name='l_talocrural'",
                                    "center='0.1101 -0.05 -0.0736' name='l_talocrural'");
  const auto r = validateText(m);
  EXPECT_TRUE(hasAt(r, "pose.ground", lineOf(m, "name='l_talocrural'"))) << dump(r);
}

TEST_F(ValidatorMutation, RotatedInTheRestPose) {
  const std::string m = replaceOnce(clean_, "name='l_knee'", "name='l_knee' rotation='1 0 0 0.3'");
  const auto r = validateText(m);
  auto d = withRule(r, "pose.rotation");
  ASSERT_EQ(d.size(), 1u) << dump(r);
  EXPECT_EQ(d[0].line, lineOf(m, "name='l_knee'"));
  // 0.3 rad = 17.19 degrees
  EXPECT_NE(d[0].message.find("17.19 degrees"), std::string::npos) << d[0].message;
}

TEST_F(ValidatorMutation, DuplicateName) {
  const std::string m = replaceOnce(clean_, "name='r_knee'", "name='l_knee'");
  const int line = lineOf(m, "DEF='hanim_r_knee'");
  const auto r = validateText(m);
  EXPECT_TRUE(hasAt(r, "name.duplicate", line)) << dump(r);
  EXPECT_TRUE(hasAt(r, "name.side", line));
  EXPECT_TRUE(hasAt(r, "pose.side", line));  // an "l_" joint at x = -0.104
}

TEST_F(ValidatorMutation, BrokenDefPrefixAndItsFix) {
  const std::string m = replaceAll(clean_, "hanim_l_hip", "joe_l_hip");  // DEF and its USE in 'joints'
  const auto r = validateText(m);
  auto d = withRule(r, "def.prefix");
  ASSERT_EQ(d.size(), 1u) << dump(r);
  EXPECT_EQ(d[0].line, lineOf(m, "DEF='joe_l_hip'"));
  EXPECT_EQ(d[0].suggestion, "hanim_l_hip");
  // --fix makes the prefix the common one again: the original bytes come back
  auto scene = x3d::Scene::loadMemory(m, "mutant.x3d");
  const validate::FixResult fix = validate::fixScene(*scene);
  EXPECT_EQ(fix.redefined, 1);
  EXPECT_TRUE(fix.text == clean_) << "fix is byte-exact";
}

TEST_F(ValidatorMutation, AliasNameRoutesAndItsFix) {
  std::string m = replaceAll(clean_, "hanim_l_talocrural", "hanim_l_ankle");  // DEF, USE and ROUTE
  m = replaceOnce(m, "name='l_talocrural'", "name='l_ankle'");
  const auto r = validateText(m);
  auto d = withRule(r, "name.alias");
  ASSERT_EQ(d.size(), 1u) << dump(r);
  EXPECT_EQ(d[0].line, lineOf(m, "name='l_ankle'"));
  EXPECT_EQ(d[0].suggestion, "l_talocrural");
  auto scene = x3d::Scene::loadMemory(m, "mutant.x3d");
  const validate::FixResult fix = validate::fixScene(*scene);
  EXPECT_EQ(fix.renamed, 1);
  EXPECT_EQ(fix.redefined, 1);
  EXPECT_TRUE(fix.text == clean_) << "name, DEF, USE and ROUTE restored byte for byte";
  const auto again = validateText(fix.text);
  EXPECT_TRUE(withRule(again, "name.alias").empty());
  EXPECT_EQ(countSeverity(again, Severity::Warning), 0u) << dump(again);
}

TEST_F(ValidatorMutation, CentimetreFigure) {
  const std::string m = scaleCoordinates(clean_, 100.0);
  const auto r = validateText(m);
  auto d = withRule(r, "pose.height");
  ASSERT_EQ(d.size(), 1u) << dump(r);
  EXPECT_EQ(d[0].line, lineOf(m, "<HAnimHumanoid"));
  EXPECT_NE(d[0].message.find("centimetres"), std::string::npos);
  // tolerances follow the height: nothing else changes
  EXPECT_EQ(countSeverity(r, Severity::Error), 0u) << dump(r);
  EXPECT_EQ(countSeverity(r, Severity::Warning), 1u) << dump(r);
  // and scaling back by the humanoid's own scale is accepted
  const auto back = validateText(replaceOnce(m, "<HAnimHumanoid DEF='hanim_humanoid'",
                                             "<HAnimHumanoid DEF='hanim_humanoid' scale='0.01 0.01 0.01'"));
  EXPECT_TRUE(withRule(back, "pose.height").empty()) << dump(back);
}

TEST_F(ValidatorMutation, DroppedWeight) {
  const std::string m = replaceOnce(clean_, "skinCoordWeight='0.5 1'", "skinCoordWeight='0.5'");
  const auto r = validateText(m);
  auto d = withRule(r, "skin.count-mismatch");
  ASSERT_EQ(d.size(), 1u) << dump(r);
  EXPECT_EQ(d[0].line, lineOf(m, "name='l_knee'"));
  // vertex 3 lost its only weight: nothing moves it any more
  auto u = withRule(r, "skin.unreferenced");
  ASSERT_EQ(u.size(), 1u);
  EXPECT_NE(u[0].message.find("1 of 4 skin vertices"), std::string::npos) << u[0].message;
}

TEST_F(ValidatorMutation, WeightSumAndRange) {
  // v2: 0.5 (knee) + 0.9 (ankle) = 1.4
  const std::string m =
      replaceOnce(clean_, "skinCoordIndex='2' skinCoordWeight='0.5'", "skinCoordIndex='2 7' skinCoordWeight='0.9 1.5'");
  const auto r = validateText(m);
  ASSERT_EQ(withRule(r, "skin.weight-sum").size(), 1u) << dump(r);
  EXPECT_NE(withRule(r, "skin.weight-sum")[0].message.find("sum 1.4"), std::string::npos);
  EXPECT_TRUE(hasAt(r, "skin.index-range", lineOf(m, "name='l_talocrural'")));   // 7 >= 4 points
  EXPECT_TRUE(hasAt(r, "skin.weight-range", lineOf(m, "name='l_talocrural'")));  // 1.5 > 1
}

TEST_F(ValidatorMutation, TranslationRoutedIntoAJoint) {
  const std::string route =
      "<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='hanim_l_knee' toField='translation'/>";
  const std::string m = replaceOnce(clean_, "</Scene>", route + "\n</Scene>");
  const auto r = validateText(m);
  auto d = withRule(r, "anim.translation");
  ASSERT_EQ(d.size(), 1u) << dump(r);
  EXPECT_EQ(d[0].line, lineOf(m, route));
}

TEST_F(ValidatorMutation, TranslatedJointAndMissingCenter) {
  std::string m = replaceOnce(clean_, "name='r_knee'", "name='r_knee' translation='0 0.01 0'");
  m = replaceOnce(m, "center='0.104 0.4867 0.0308' name='l_knee'", "name='l_knee'");
  const auto r = validateText(m);
  EXPECT_TRUE(hasAt(r, "pose.translation", lineOf(m, "name='r_knee'"))) << dump(r);
  EXPECT_TRUE(hasAt(r, "pose.center", lineOf(m, "name='l_knee'")));
}

TEST_F(ValidatorMutation, LoaDeclaredAboveTheSkeletonOrRequestedBelowIt) {
  // loa 4 declared on the LOA-3 skeleton: incomplete (a missing joint is not a parent problem) ...
  const auto loa4 = validateText(replaceOnce(clean_, "loa='3'", "loa='4'"));
  auto inc = withRule(loa4, "loa.incomplete");
  ASSERT_EQ(inc.size(), 1u);
  // 146 - 94 = 52 joints missing
  EXPECT_NE(inc[0].message.find("146 joints but 52 are missing"), std::string::npos) << inc[0].message;
  EXPECT_TRUE(withRule(loa4, "hierarchy.parent").empty());
  // ... and --loa 2 on it: the 23 LOA-3 joints exceed it
  validate::Options o;
  o.loa = 2;
  EXPECT_EQ(withRule(validateText(clean_, "mutant.x3d", o), "loa.exceeds").size(), 23u);
}

TEST_F(ValidatorMutation, NoJointsListAtAll) {
  // Every <HAnimJoint USE=... containerField='joints'/> removed: one warning on the humanoid naming
  // how many joints go unlisted, not 94 joints.missing.
  static const std::regex listed("\\s*<HAnimJoint USE='[^']*' containerField='joints'/>");
  const std::string m = std::regex_replace(clean_, listed, "");
  ASSERT_EQ(m.find("containerField='joints'"), std::string::npos);
  const auto r = validateText(m);
  const auto empty = withRule(r, "joints.empty");
  ASSERT_EQ(empty.size(), 1u) << dump(r);
  EXPECT_EQ(empty[0].line, lineOf(m, "<HAnimHumanoid"));
  EXPECT_EQ(empty[0].severity, Severity::Warning);
  EXPECT_NE(empty[0].message.find("none of its 94 joints"), std::string::npos) << empty[0].message;
  EXPECT_TRUE(withRule(r, "joints.missing").empty());
}

TEST_F(ValidatorMutation, SegmentGeometryNearItsJointIsFine) {
  // An upper arm from the shoulder center (0.2029 1.4376 -0.0387) down to the elbow, as points and
  // as a box in a Transform: both touch the shoulder's center.
  std::string m = replaceOnce(
      clean_, "name='l_upperarm'>",
      "name='l_upperarm'><Shape><IndexedLineSet coordIndex='0 1'><Coordinate point='0.2 1.44 -0.04 0.2 1.14 -0.07'/>"
      "</IndexedLineSet></Shape><Transform translation='0.2 1.3 -0.05'><Shape><Box size='0.1 0.3 0.1'/></Shape>"
      "</Transform>");
  const auto r = validateText(m);
  EXPECT_TRUE(withRule(r, "segment.far").empty()) << dump(r);
  EXPECT_EQ(countSeverity(r, Severity::Warning), 0u) << dump(r);
}

TEST_F(ValidatorMutation, SegmentGeometryFarFromItsJoint) {
  // Points modelled at the origin: the box [0, 0.05] x [-0.3, 0] x [0, 0] lies
  // sqrt(0.1529^2 + 1.4376^2 + 0.0387^2) = 1.446 from the shoulder center.
  std::string points =
      replaceOnce(clean_, "name='l_upperarm'>",
                  "name='l_upperarm'><Shape><IndexedLineSet coordIndex='0 1'><Coordinate point='0 0 0 0.05 -0.3 0'/>"
                  "</IndexedLineSet></Shape>");
  auto far = withRule(validateText(points), "segment.far");
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].line, lineOf(points, "name='l_upperarm'"));
  EXPECT_EQ(far[0].node, "hanim_l_upperarm");
  EXPECT_NE(far[0].message.find("lies 1.45 from the center of joint 'l_shoulder'"), std::string::npos)
      << far[0].message;
  // A 0.1 m box translated to 0.2 0.3 -0.05: x and z cover the center, y ends at 0.35, so the
  // distance is 1.4376 - 0.35 = 1.0876 (the Transform is applied).
  std::string box = replaceOnce(clean_, "name='l_upperarm'>",
                                "name='l_upperarm'><Transform translation='0.2 0.3 -0.05'><Shape><Box size='0.1 0.1 "
                                "0.1'/></Shape></Transform>");
  far = withRule(validateText(box), "segment.far");
  ASSERT_EQ(far.size(), 1u);
  EXPECT_NE(far[0].message.find("lies 1.09 from"), std::string::npos) << far[0].message;
}

TEST_F(ValidatorMutation, JointInsideASegmentIsAWarning) {
  // Browsers draw a joint below a segment and x3d2ogre converts it: a warning, not an error.
  std::string m =
      replaceOnce(clean_, "name='l_upperarm'>",
                  "name='l_upperarm'><HAnimJoint DEF='hanim_x_band' name='x_band' center='0.21 1.3 -0.05'/>");
  m = replaceOnce(m, "<HAnimJoint USE='hanim_humanoid_root' containerField='joints'/>",
                  "<HAnimJoint USE='hanim_humanoid_root' containerField='joints'/><HAnimJoint USE='hanim_x_band' "
                  "containerField='joints'/>");
  const auto r = validateText(m);
  const auto nested = withRule(r, "hierarchy.joint-in-segment");
  ASSERT_EQ(nested.size(), 1u) << dump(r);
  EXPECT_EQ(nested[0].severity, Severity::Warning);
  EXPECT_NE(nested[0].message.find("inside a segment of joint 'l_shoulder'"), std::string::npos) << nested[0].message;
  EXPECT_EQ(countSeverity(r, Severity::Error), 0u) << dump(r);
  EXPECT_EQ(countSeverity(r, Severity::Warning), 1u) << dump(r);
}
