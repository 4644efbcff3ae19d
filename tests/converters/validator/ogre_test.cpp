// hanim-validate on OGRE .skeleton.xml files written by core's writer: bone names and parents
// against the H-Anim tables, bind rotations (R3.3) and non-root translations in clips (R3.7).
#include "core/hanim_tables.h"
#include "core/ogre_xml.h"
#include "core/quaternion.h"
#include "tests/converters/validator/test_util.h"
#include "tests/support/test_model.h"

using namespace hanim;
using namespace hanim::test;

namespace {

validate::FileReport validateXml(const std::string& xml, const std::string& name = "model.skeleton.xml") {
  const XmlDocument doc = XmlDocument::parseMemory(xml, name);
  return validate::validateSkeletonDocument(doc, name);
}

/// A LOA-1 skeleton in the default pose from the X3DUOM's suggested centres (hanim_tables), bones
/// placed at centre - parent centre with identity rotations, as x3d2ogre writes them (hanim.md §4.5).
Skeleton loa1Skeleton() {
  Skeleton s;
  for (const JointInfo* j : jointsAtLoa(1)) {
    Bone b;
    b.name = j->name;
    const std::string parent = *expectedParent(j->name, 1);
    b.parent = parent.empty() ? -1 : s.find(parent);
    glm::dvec3 c = j->defaultCenter.value;
    if (b.parent >= 0) c -= findJoint(parent)->defaultCenter.value;
    b.bind.translation = glm::vec3(c);
    s.bones.push_back(b);
  }
  return s;
}

}  // namespace

TEST(ValidatorOgre, DefaultPoseLoa1SkeletonIsClean) {
  for (const JointInfo* j : jointsAtLoa(1)) ASSERT_TRUE(j->defaultCenter.present) << j->name;
  const auto r = validateXml(writeSkeletonXml(loa1Skeleton(), {}));
  EXPECT_EQ(countSeverity(r, Severity::Error), 0u) << dump(r);
  EXPECT_EQ(countSeverity(r, Severity::Warning), 0u) << dump(r);
  EXPECT_EQ(r.humanoids[0].joints, 18);
  EXPECT_EQ(r.humanoids[0].completeLoa, 1);
  EXPECT_EQ(r.humanoids[0].humanoid, std::string("model"));
}

TEST(ValidatorOgre, TestModelBindRotationsAreFlagged) {
  const std::string xml = writeSkeletonXml(testSkeleton(), testClips());
  const auto r = validateXml(xml);
  // test_model.cpp: humanoid_root 30 deg about z, r_shoulder 15 about y, vl5 10 about x,
  // l_shoulder 20 about -y then 90 about z, l_radiocarpal 45 about x; l_elbow identity.
  auto rot = withRule(r, "pose.rotation");
  ASSERT_EQ(rot.size(), 5u) << dump(r);
  std::set<std::string> bones;
  for (const Diagnostic& d : rot) bones.insert(d.node);
  EXPECT_EQ(bones, (std::set<std::string>{"humanoid_root", "r_shoulder", "vl5", "l_shoulder", "l_radiocarpal"}));
  for (const Diagnostic& d : rot) {
    EXPECT_EQ(d.line, lineOf(xml, "name=\"" + d.node + "\""));
    EXPECT_EQ(d.severity, Severity::Error);
  }
  // composite l_shoulder: cos(a/2) = cos(10)cos(45) - (sin10 * -y).(sin45 * z) = 0.696364 -> a = 2 acos(0.696364)
  // = 91.728 deg
  for (const Diagnostic& d : rot) {
    if (d.node == "l_shoulder") {
      EXPECT_NE(d.message.find("91.73 degrees"), std::string::npos) << d.message;
    }
  }
  // its clips translate only the root (R3.7 allows that)
  EXPECT_TRUE(withRule(r, "anim.translation").empty()) << dump(r);
  // the bones are standard and their parents right (vl5 stands in for the absent spine and clavicles)
  EXPECT_TRUE(withRule(r, "hierarchy.parent").empty()) << dump(r);
  EXPECT_TRUE(withRule(r, "name.nonstandard").empty());
}

TEST(ValidatorOgre, ClipTranslatingANonRootBone) {
  const Skeleton s = loa1Skeleton();
  Clip c;
  c.name = "stretch";
  c.length = 1.0f;
  Track t;
  t.bone = "l_elbow";
  const glm::vec3 bind = s.bones[s.find("l_elbow")].bind.translation;
  t.keys = {Key{0.0f, Transform{bind, {1, 0, 0, 0}, glm::vec3(1)}},
            Key{1.0f, Transform{bind + glm::vec3(0, 0.1f, 0), {1, 0, 0, 0}, glm::vec3(1)}}};
  c.tracks.push_back(t);
  const std::string xml = writeSkeletonXml(s, {c});
  const auto r = validateXml(xml);
  auto d = withRule(r, "anim.translation");
  ASSERT_EQ(d.size(), 1u) << dump(r);
  EXPECT_EQ(d[0].severity, Severity::Warning);
  EXPECT_EQ(d[0].line, lineOf(xml, "<track bone=\"l_elbow\""));
  EXPECT_NE(d[0].message.find("by up to 0.1"), std::string::npos) << d[0].message;
}

TEST(ValidatorOgre, AliasWrongParentAndInsertedBone) {
  Skeleton s = loa1Skeleton();
  s.bones[s.find("l_talocrural")].name = "l_ankle";           // 1.x name
  s.bones[s.find("r_hip")].parent = s.find("humanoid_root");  // KoreanCharacter's defect
  // an extra bone between l_elbow and l_radiocarpal
  Bone x;
  x.name = "x_twist";
  x.parent = s.find("l_elbow");
  s.bones.push_back(x);
  s.bones[s.find("l_radiocarpal")].parent = static_cast<int>(s.bones.size()) - 1;
  const std::string xml = writeSkeletonXml(s, {});
  const auto r = validateXml(xml);
  auto alias = withRule(r, "name.alias");
  ASSERT_EQ(alias.size(), 1u) << dump(r);
  EXPECT_EQ(alias[0].suggestion, "l_talocrural");
  EXPECT_EQ(alias[0].line, lineOf(xml, "name=\"l_ankle\""));
  auto parent = withRule(r, "hierarchy.parent");
  ASSERT_EQ(parent.size(), 1u) << dump(r);
  EXPECT_EQ(parent[0].node, "r_hip");
  EXPECT_EQ(parent[0].suggestion, "sacroiliac");
  auto inserted = withRule(r, "hierarchy.inserted");
  ASSERT_EQ(inserted.size(), 1u);
  EXPECT_EQ(inserted[0].node, "x_twist");
  EXPECT_EQ(r.humanoids[0].completeLoa, 1) << "l_ankle counts as l_talocrural";
}

TEST(ValidatorOgre, BrokenSkeletonIsOneError) {
  // no <bonehierarchy>: the reader refuses it (ogre_xml.h), the validator reports it, no crash
  const auto r = validateXml(
      "<skeleton><bones><bone id=\"0\" name=\"humanoid_root\"><position x=\"0\" y=\"1\" z=\"0\"/>"
      "<rotation angle=\"0\"><axis x=\"1\" y=\"0\" z=\"0\"/></rotation></bone></bones></skeleton>");
  EXPECT_EQ(countSeverity(r, Severity::Error), 1u) << dump(r);
  EXPECT_EQ(validate::exitStatus({r}, false), 1);
}
