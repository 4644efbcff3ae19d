// The H-Anim 2.0 tables (hanim.md §1, §2.4; data from hanim-joints.tsv).
#include "core/hanim_tables.h"

#include <gtest/gtest.h>

#include <set>

using namespace hanim;

TEST(HAnimTables, CountsPerLoa) {
  EXPECT_EQ(standardJoints().size(), 146u);
  EXPECT_EQ(jointsAtLoa(0).size(), 1u);
  EXPECT_EQ(jointsAtLoa(1).size(), 18u);
  EXPECT_EQ(jointsAtLoa(2).size(), 71u);
  EXPECT_EQ(jointsAtLoa(3).size(), 94u);
  EXPECT_EQ(jointsAtLoa(4).size(), 146u);
  EXPECT_EQ(standardSites().size(), 118u);
}

TEST(HAnimTables, NamesAreUniqueAndParentsExist) {
  std::set<std::string> names;
  for (const JointInfo& j : standardJoints()) EXPECT_TRUE(names.insert(j.name).second) << j.name;
  for (const JointInfo& j : standardJoints()) {
    if (std::string(j.name) == "humanoid_root") continue;
    EXPECT_TRUE(isStandardJoint(j.parent)) << j.name << " -> " << j.parent;
  }
  // at every LOA, each member's expected parent is itself a member of that LOA (nearest present ancestor)
  for (int loa = 1; loa <= 4; ++loa)
    for (const JointInfo* j : jointsAtLoa(loa)) {
      const auto p = expectedParent(j->name, loa);
      ASSERT_TRUE(p.has_value()) << j->name;
      if (p->empty()) continue;
      EXPECT_LE(jointLoa(*p), loa) << j->name << " at LOA " << loa << " -> " << *p;
    }
}

TEST(HAnimTables, ParentsAtLoa1) {
  EXPECT_EQ(expectedParent("skullbase", 1).value(), "vl5");
  EXPECT_EQ(expectedParent("l_shoulder", 1).value(), "vl5");
  EXPECT_EQ(expectedParent("r_shoulder", 1).value(), "vl5");
  EXPECT_EQ(expectedParent("vl5", 1).value(), "humanoid_root");
  EXPECT_EQ(expectedParent("l_metatarsophalangeal_2", 1).value(), "l_talocrural");
  EXPECT_FALSE(expectedParent("vc2", 1).has_value()) << "vc2 is not part of LOA1";
}

TEST(HAnimTables, ParentsAtLoa2to4) {
  EXPECT_EQ(expectedParent("skullbase", 2).value(), "vc2");
  EXPECT_EQ(expectedParent("skullbase", 3).value(), "vc1");
  EXPECT_EQ(expectedParent("skullbase", 4).value(), "vc1");
  EXPECT_EQ(expectedParent("l_shoulder", 2).value(), "l_acromioclavicular");
  EXPECT_EQ(expectedParent("l_sternoclavicular", 2).value(), "vt1");
  EXPECT_EQ(expectedParent("l_carpometacarpal_1", 2).value(), "l_radiocarpal");
  EXPECT_EQ(expectedParent("l_carpometacarpal_1", 4).value(), "l_midcarpal_1");
  EXPECT_EQ(expectedParent("r_carpometacarpal_5", 4).value(), "r_midcarpal_4_5");
  EXPECT_EQ(expectedParent("humanoid_root", 4).value(), "");
  EXPECT_FALSE(expectedParent("x_pigtail", 4).has_value());
}

TEST(HAnimTables, Loa) {
  EXPECT_EQ(jointLoa("humanoid_root"), 0);
  EXPECT_EQ(jointLoa("l_knee"), 1);
  EXPECT_EQ(jointLoa("vt1"), 2);
  EXPECT_EQ(jointLoa("temporomandibular"), 3);
  EXPECT_EQ(jointLoa("l_midcarpal_4_5"), 4);
  EXPECT_EQ(jointLoa("l_ankle"), -1);
}

TEST(HAnimTables, Hanim1Aliases) {
  EXPECT_EQ(jointAlias("HumanoidRoot")->standard, "humanoid_root");
  EXPECT_EQ(jointAlias("l_ankle")->standard, "l_talocrural");
  EXPECT_EQ(jointAlias("r_wrist")->standard, "r_radiocarpal");
  EXPECT_EQ(jointAlias("l_subtalar")->standard, "l_tarsometatarsal_2");
  EXPECT_EQ(jointAlias("l_midtarsal")->standard, "l_metatarsophalangeal_2");
  EXPECT_EQ(jointAlias("l_metatarsal")->standard, "l_tarsal_distal_interphalangeal_2");
  EXPECT_EQ(jointAlias("r_metatarsal")->standard, "r_tarsal_distal_interphalangeal_2");
  EXPECT_EQ(jointAlias("l_thumb1")->standard, "l_carpometacarpal_1");
  EXPECT_EQ(jointAlias("l_index3")->standard, "l_carpal_distal_interphalangeal_2");
  EXPECT_EQ(jointAlias("r_pinky0")->standard, "r_carpometacarpal_5");
  EXPECT_EQ(jointAlias("l_ankle")->kind, AliasKind::Hanim1);
}

TEST(HAnimTables, UnnumberedFootAliasesAndSpellings) {
  EXPECT_EQ(jointAlias("l_metatarsophalangeal")->standard, "l_metatarsophalangeal_2");
  EXPECT_EQ(jointAlias("r_tarsometatarsal")->standard, "r_tarsometatarsal_2");
  EXPECT_EQ(jointAlias("l_tarsal_interphalangeal")->standard, "l_tarsal_distal_interphalangeal_2");
  EXPECT_EQ(jointAlias("l_tarsal_interphalangeal")->kind, AliasKind::Loa123Figure);
  EXPECT_EQ(jointAlias("v15")->standard, "vl5");
  EXPECT_EQ(jointAlias("v15")->kind, AliasKind::DigitOne);
  EXPECT_EQ(jointAlias("l_calcaneuscuboid")->standard, "l_calcaneocuboid");
  EXPECT_EQ(jointAlias("SIJ")->standard, "sacroiliac");
}

TEST(HAnimTables, StandardNamesAreNotAliases) {
  EXPECT_FALSE(jointAlias("l_talocrural").has_value());
  EXPECT_FALSE(jointAlias("l_tarsal_distal_interphalangeal_1").has_value()) << "JinLOA4's non-standard name";
  EXPECT_FALSE(isStandardJoint("l_tarsal_distal_interphalangeal_1"));
  EXPECT_EQ(standardJointName("l_ankle").value(), "l_talocrural");
  EXPECT_EQ(standardJointName("vl5").value(), "vl5");
  EXPECT_FALSE(standardJointName("x_hair").has_value());
}

TEST(HAnimTables, Sites) {
  const SiteInfo* s = findSite("skull_vertex");
  ASSERT_NE(s, nullptr);
  EXPECT_STREQ(s->parentJoint, "skullbase");
  EXPECT_NE(findSite("l_carpal_distal_phalanx_2_tip"), nullptr);
  EXPECT_EQ(findSite("no_such_site_pt"), nullptr);
}

TEST(HAnimTables, DefaultCentresAreOnTheRightSide) {
  // R3.1: +X is the humanoid's left
  for (const JointInfo& j : standardJoints()) {
    if (!j.defaultCenter.present) continue;
    const std::string n = j.name;
    if (n.rfind("l_", 0) == 0) {
      EXPECT_GT(j.defaultCenter.value.x, 0.0) << n;
    } else if (n.rfind("r_", 0) == 0) {
      EXPECT_LT(j.defaultCenter.value.x, 0.0) << n;
    }
  }
}
