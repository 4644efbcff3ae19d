// A joint placed below a segment of another joint (legal X3D: a segment's children are any child
// nodes, and browsers draw it) joins the skeleton under its enclosing joint, with a warning; its
// shapes and sites come along, and the transforms on the way down are part of its frame. Worked
// out by hand and checked on what OGRE itself plays (x3d2ogre --binary, libOgreMain).
#include "core/ogre_xml.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";

// vc7 pivots at (0 1.5 0). Its segment holds a Transform (0 0.1 0) holding the joint skullbase,
// centre (0 1.6 0) in that frame: at (0 1.7 0) in the humanoid. skullbase's segment has a 2 cm box
// at its centre and a site at its top. The clip turns vc7 by 90° about +X.
const char* kFile = R"(<?xml version='1.0' encoding='UTF-8'?>
<X3D profile='Immersive' version='4.0'><Scene>
<HAnimHumanoid DEF='hanim_n' name='n' version='2.0'>
  <HAnimJoint DEF='hanim_humanoid_root' containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimJoint DEF='hanim_vc7' name='vc7' center='0 1.5 0'>
      <HAnimSegment DEF='hanim_c7' name='c7'>
        <Transform translation='0 0.1 0'>
          <HAnimJoint DEF='hanim_skullbase' name='skullbase' center='0 1.6 0'>
            <HAnimSegment DEF='hanim_skull' name='skull'>
              <Transform translation='0 1.6 0'><Shape><Box size='0.02 0.02 0.02'/></Shape></Transform>
            </HAnimSegment>
            <HAnimSite DEF='hanim_skull_tip' name='skull_tip' translation='0 1.8 0'/>
          </HAnimJoint>
        </Transform>
      </HAnimSegment>
    </HAnimJoint>
  </HAnimJoint>
</HAnimHumanoid>
<TimeSensor DEF='Nod' cycleInterval='1'/>
<OrientationInterpolator DEF='O' key='0 1' keyValue='1 0 0 1.5707963267948966, 1 0 0 1.5707963267948966'/>
<ROUTE fromNode='Nod' fromField='fraction_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='hanim_vc7' toField='set_rotation'/>
</Scene></X3D>
)";

}  // namespace

TEST(NestedJoint, AJointInASegmentJoinsTheSkeletonWithItsShapesAndSites) {
  TempDir dir;
  writeText(dir.file("n.x3d"), kFile);
  const RunResult r = run({kTool, dir.file("n.x3d"), "-o", dir.file("out"), "--binary"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("n.x3d:8:11: warning: joint 'skullbase' is inside segment 'c7' of joint 'vc7'"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("[hierarchy.joint-in-segment]"), std::string::npos);

  const SkeletonFile sk = readSkeletonXmlFile(dir.file("out/n.skeleton.xml"));
  ASSERT_EQ(sk.skeleton.bones.size(), 3u);
  const int skull = sk.skeleton.find("skullbase"), vc7 = sk.skeleton.find("vc7");
  ASSERT_GE(skull, 0);
  EXPECT_EQ(sk.skeleton.bones[size_t(skull)].parent, vc7);

  OgreOracle ogre(dir.file("out"));
  // Bind pose: skullbase at (0 1.7 0): the Transform's 0.1 plus its centre 1.6.
  for (const OgreBone& b : ogre.pose("n.skeleton", {}))
    if (b.name == "skullbase") EXPECT_NEAR(glm::length(b.position - glm::dvec3(0, 1.7, 0)), 0.0, 1e-6);
  // vc7 turned 90° about +X: skullbase, 0.2 above vc7's pivot, goes to (0 1.5 0.2).
  for (const OgreBone& b : ogre.pose("n.skeleton", {{"Nod", 0.5f, 1.0f}}))
    if (b.name == "skullbase") EXPECT_NEAR(glm::length(b.position - glm::dvec3(0, 1.5, 0.2)), 0.0, 1e-5);
  // The box came along: its 8 corners (and the split vertices) sit around (0 1.7 0) at rest and
  // around (0 1.5 0.2) in the clip; its centre is the mean of the vertices.
  const auto rest = ogre.skinnedPositions("n.mesh", {});
  const auto nod = ogre.skinnedPositions("n.mesh", {{"Nod", 0.5f, 1.0f}});
  ASSERT_EQ(rest.size(), 1u);
  glm::dvec3 a(0.0), b(0.0);
  for (const glm::vec3& v : rest[0]) a += glm::dvec3(v);
  for (const glm::vec3& v : nod[0]) b += glm::dvec3(v);
  a /= double(rest[0].size());
  b /= double(nod[0].size());
  EXPECT_NEAR(glm::length(a - glm::dvec3(0, 1.7, 0)), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(b - glm::dvec3(0, 1.5, 0.2)), 0.0, 1e-5);

  // The normalised document shows the joint, and its site, under vc7.
  const RunResult view = run({kTool, "--normalized", dir.file("n.x3d")});
  const size_t vc7At = view.out.find("name=\"vc7\""), skullAt = view.out.find("name=\"skullbase\"");
  const size_t siteAt = view.out.find("name=\"skull_tip\"");
  ASSERT_NE(skullAt, std::string::npos) << view.out;
  EXPECT_LT(vc7At, skullAt);
  EXPECT_LT(skullAt, siteAt);
  EXPECT_NE(view.out.find("h:via=\""), std::string::npos);
}

// A segment holding a DAG of USEd groups (2^16 paths through 16 DEFs, under the expansion limit) is
// walked once per node: the
// conversion ends at once, and a group holding a joint USEd twice puts the joint at its first
// place, with a warning naming the second.
TEST(NestedJoint, UsedGroupsInASegmentAreWalkedOnceEach) {
  std::string groups = "<Group DEF='g0'><Shape><Box/></Shape></Group>";
  for (int i = 1; i <= 16; ++i)
    groups += "<Group DEF='g" + std::to_string(i) + "'><Group USE='g" + std::to_string(i - 1) + "'/><Group USE='g" +
              std::to_string(i - 1) + "'/></Group>";
  const std::string file = std::string(R"(<?xml version='1.0' encoding='UTF-8'?>
<X3D profile='Immersive' version='4.0'><Scene>
<HAnimHumanoid DEF='hanim_n' name='n' version='2.0'>
  <HAnimJoint DEF='hanim_humanoid_root' containerField='skeleton' name='humanoid_root'>
    <HAnimSegment DEF='hanim_sacrum' name='sacrum'>)") +
                           "<Group DEF='dag'>" + groups + R"(</Group>
      <Group DEF='withJoint'><HAnimJoint DEF='hanim_sacroiliac' name='sacroiliac'/></Group>
      <Group USE='withJoint'/>
    </HAnimSegment>
  </HAnimJoint>
</HAnimHumanoid></Scene></X3D>
)";
  TempDir dir;
  writeText(dir.file("dag.x3d"), file);
  const RunResult r = run({kTool, dir.file("dag.x3d"), "-o", dir.path(), "--clips-only", "--report", "json"});
  EXPECT_LE(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("joint 'sacroiliac' is inside segment 'sacrum'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Group 'withJoint' holding joints is reached twice in the skeleton (USE); its joints join at "
                       "the first place only [hanim.structure]"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("\"joints\": 2"), std::string::npos) << r.out;
}
