// Generated worst cases for the X3D reader, the converter and the validator (docs/reliability.md): a DEF/USE
// bomb is refused before anything is expanded, and long attribute lists, many siblings, many
// joints and many routes cost time linear in their size (growth ratio from n to 8n, see
// tests/support/growth.h), not quadratic.
#include "converters/validator/validator.h"
#include "converters/x3d/scene.h"
#include "converters/x3d2ogre/conversion.h"
#include "tests/support/growth.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <string>

using namespace hanim;
using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";

// A humanoid with `joints` inside humanoid_root (after its segment holding `segment`), the USE
// list `jointUses`, and `tail` after the humanoid (interpolators, ROUTEs).
std::string humanoid(const std::string& segment, const std::string& joints = "", const std::string& jointUses = "",
                     const std::string& tail = "") {
  return "<?xml version=\"1.0\"?>\n<X3D version=\"4.0\" profile=\"Full\"><Scene>\n"
         "<HAnimHumanoid DEF=\"hanim_W\" name=\"W\" version=\"2.0\">\n"
         "<HAnimJoint DEF=\"hanim_humanoid_root\" name=\"humanoid_root\" center=\"0 1 0\" "
         "containerField=\"skeleton\">\n"
         "<HAnimSegment name=\"sacrum\">\n" +
         segment + "\n</HAnimSegment>\n" + joints +
         "</HAnimJoint>\n<HAnimJoint USE=\"hanim_humanoid_root\" containerField=\"joints\"/>\n" + jointUses +
         "</HAnimHumanoid>\n" + tail + "</Scene></X3D>\n";
}

// n quads in one IndexedFaceSet: two long attribute lists (point, coordIndex).
std::string longAttributeLists(int n) {
  std::string points, index;
  for (int i = 0; i <= n; ++i) points += std::to_string(i * 0.001) + " 1 0 " + std::to_string(i * 0.001) + " 1.1 0 ";
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i;
    index += std::to_string(a) + " " + std::to_string(a + 2) + " " + std::to_string(a + 3) + " " +
             std::to_string(a + 1) + " -1 ";
  }
  return humanoid("<Shape><IndexedFaceSet coordIndex=\"" + index + "\"><Coordinate point=\"" + points +
                  "\"/></IndexedFaceSet></Shape>");
}

// n sibling Transforms, each USE-ing one DEF'd Shape.
std::string manyUsedSiblings(int n) {
  std::string s = "<Shape DEF=\"Part\"><Box size=\"0.01 0.01 0.01\"/></Shape>\n";
  for (int i = 0; i < n; ++i)
    s += "<Transform translation=\"" + std::to_string(i * 0.01) + " 1 0\"><Shape USE=\"Part\"/></Transform>\n";
  return humanoid(s);
}

// n joints under humanoid_root, each animated by its own interpolator from one TimeSensor.
std::string manyJointsAndRoutes(int n) {
  std::string joints, uses, tail = "<TimeSensor DEF=\"T\" cycleInterval=\"2\"/>\n";
  for (int i = 0; i < n; ++i) {
    const std::string j = "j" + std::to_string(i);
    joints +=
        "<HAnimJoint DEF=\"hanim_" + j + "\" name=\"" + j + "\" center=\"" + std::to_string(i * 0.01) + " 1 0\"/>\n";
    uses += "<HAnimJoint USE=\"hanim_" + j + "\" containerField=\"joints\"/>\n";
    tail += "<OrientationInterpolator DEF=\"R" + j +
            "\" key=\"0 0.5 1\" keyValue=\"1 0 0 0 1 0 0 0.5 1 0 0 0\"/>\n"
            "<ROUTE fromNode=\"T\" fromField=\"fraction_changed\" toNode=\"R" +
            j +
            "\" toField=\"set_fraction\"/>\n"
            "<ROUTE fromNode=\"R" +
            j + "\" fromField=\"value_changed\" toNode=\"hanim_" + j + "\" toField=\"set_rotation\"/>\n";
  }
  return humanoid("<Shape><Box/></Shape>", joints, uses, tail);
}

void convert(const TempDir& dir, const std::string& text) {
  const std::string path = dir.path() + "/w.x3d";
  writeText(path, text);
  Diagnostics d;
  const x3d::Conversion c = x3d::convertX3d(path, {}, d);
  ASSERT_FALSE(d.hasErrors()) << d.format().substr(0, 1000);
  ASSERT_GT(c.summary.bones, 0u);
}

void validateText(const std::string& text) {
  const auto scene = x3d::Scene::loadMemory(text, "w.x3d");
  const validate::FileReport r = validate::validateScene(*scene);
  ASSERT_EQ(r.humanoids.size(), 1u);
}

}  // namespace

TEST(X3dWorstCase, ADefUseBombIsRefusedBeforeExpansion) {
  // g_i holds two USEs of g_{i-1}: 40 levels would be 2^40 boxes.
  std::string defs = "<Group DEF=\"g0\"><Shape><Box/></Shape></Group>\n";
  for (int i = 1; i < 40; ++i)
    defs += "<Group DEF=\"g" + std::to_string(i) + "\"><Group USE=\"g" + std::to_string(i - 1) + "\"/><Group USE=\"g" +
            std::to_string(i - 1) + "\"/></Group>\n";
  TempDir dir;
  const std::string in = dir.path() + "/bomb.x3d";
  writeText(in, humanoid(defs));
  const RunResult r = run({kTool, in, "-o", dir.path() + "/out"});
  EXPECT_EQ(r.exitCode, 1);
  // The outermost USE that alone crosses 2,000,000 nodes: g_i repeats 2^(i+1) - 1 + 2^i ... the
  // subtree of g20 has 2^21 * 2 - 1 = 4,194,303 nodes (each level: the Group, its two USE nodes
  // standing for g_{i-1}; g0 = Group + Shape + Box = 3), so the first USE over the limit names g20.
  EXPECT_NE(r.err.find("error: USE='g"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("over the limit of 2000000 for the whole scene; nothing was expanded [limit]"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fileExists(dir.path() + "/out/bomb.mesh.xml"));
  EXPECT_FALSE(fileExists(dir.path() + "/out/bomb.skeleton.xml"));
  // The validator reports the same, as a diagnostic.
  const validate::FileReport v = validate::validateFile(in);
  ASSERT_FALSE(v.humanoids.empty());
  EXPECT_NE(v.humanoids[0].diagnostics.format().find("[limit]"), std::string::npos);
}

TEST(X3dWorstCase, ExpansionLimitsCountUsedSubtreesOnce) {
  // A Group holding 2 joints, written once and USEd twice: humanoid_root + 3 x 2 = 7 joints. The
  // humanoid's joints list (USE of humanoid_root) is a list of references and does not count again.
  const std::string text = humanoid("<Shape><Box/></Shape>",
                                    "<Group DEF=\"G\"><HAnimJoint name=\"a\"/><HAnimJoint name=\"b\"/></Group>"
                                    "<Group USE=\"G\"/><Group USE=\"G\"/>");
  x3d::LoadOptions lo;
  lo.expansion.maxJoints = 7;  // humanoid_root + 3 x 2 = 7: at the limit, accepted
  EXPECT_NO_THROW(x3d::Scene::loadMemory(text, "j.x3d", lo));
  lo.expansion.maxJoints = 6;
  try {
    x3d::Scene::loadMemory(text, "j.x3d", lo);
    FAIL() << "7 joints passed a limit of 6";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.rule, "limit");
    EXPECT_NE(std::string(e.what()).find("7 joints"), std::string::npos) << e.what();
  }
}

namespace {

// Prototypes P0..Pk: P0's body is a Group; each P(i)'s body is a Group holding three instances of
// P(i-1). The scene holds one instance of Pk.
std::string nestedPrototypes(int k) {
  std::string s =
      "<?xml version=\"1.0\"?>\n<X3D version=\"3.3\"><Scene>\n"
      "<ProtoDeclare name=\"P0\"><ProtoInterface/><ProtoBody><Group/></ProtoBody></ProtoDeclare>\n";
  for (int i = 1; i <= k; ++i) {
    const std::string inner = "<ProtoInstance name=\"P" + std::to_string(i - 1) + "\"/>";
    s += "<ProtoDeclare name=\"P" + std::to_string(i) + "\"><ProtoInterface/><ProtoBody><Group>" + inner + inner +
         inner + "</Group></ProtoBody></ProtoDeclare>\n";
  }
  return s + "<ProtoInstance name=\"P" + std::to_string(k) + "\"/>\n</Scene></X3D>\n";
}

}  // namespace

TEST(X3dWorstCase, ARecursivePrototypeIsExpandedOnceAndNamedAtEachSelfInstance) {
  // Tree's body holds three Trees: expanded as it is read, it would never end (3^depth nodes).
  const std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<X3D version=\"3.3\"><Scene>\n"
      "<ProtoDeclare name=\"Tree\"><ProtoInterface/><ProtoBody>\n"
      "<Group><ProtoInstance name=\"Tree\"/><ProtoInstance name=\"Tree\"/><ProtoInstance name=\"Tree\"/></Group>\n"
      "</ProtoBody></ProtoDeclare>\n"
      "<ProtoInstance name=\"Tree\"/>\n"
      "</Scene></X3D>\n";
  const auto scene = x3d::Scene::loadMemory(text, "tree.x3d", {});
  // Scene, the Tree instance, its Group, and the three inner Trees, kept unexpanded.
  EXPECT_EQ(scene->allNodes().size(), 6u);
  const std::string d = scene->diagnostics.format();
  // `<Group>` takes columns 1-7 of line 4 and each `<ProtoInstance name="Tree"/>` 28 more.
  for (const char* at : {"tree.x3d:4:8: warning", "tree.x3d:4:36: warning", "tree.x3d:4:64: warning"})
    EXPECT_NE(d.find(std::string(at) + ": ProtoInstance 'Tree' inside the body of its own prototype"),
              std::string::npos)
        << at << "\n"
        << d;
  EXPECT_EQ(scene->diagnostics.count(Severity::Warning), 3u) << d;
}

TEST(X3dWorstCase, APrototypeRecursiveThroughAnotherIsCaughtWhereItComesBack) {
  const std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<X3D version=\"3.3\"><Scene>\n"
      "<ProtoDeclare name=\"A\"><ProtoInterface/><ProtoBody><ProtoInstance name=\"B\"/></ProtoBody></ProtoDeclare>\n"
      "<ProtoDeclare name=\"B\"><ProtoInterface/><ProtoBody><ProtoInstance name=\"A\"/></ProtoBody></ProtoDeclare>\n"
      "<ProtoInstance name=\"A\"/>\n"
      "</Scene></X3D>\n";
  const auto scene = x3d::Scene::loadMemory(text, "ab.x3d", {});
  // A's body holds a B, whose body holds an A: Scene, A, B and the inner A kept unexpanded, named
  // at line 4 after `<ProtoDeclare name="B"><ProtoInterface/><ProtoBody>` (51 columns).
  EXPECT_EQ(scene->allNodes().size(), 4u);
  EXPECT_NE(scene->diagnostics.format().find("ab.x3d:4:52: warning: ProtoInstance 'A' inside the body of its own"),
            std::string::npos)
      << scene->diagnostics.format();
  const std::string viaB =
      "<?xml version=\"1.0\"?>\n"
      "<X3D version=\"3.3\"><Scene>\n"
      "<ProtoDeclare name=\"A\"><ProtoInterface/><ProtoBody><Group/></ProtoBody></ProtoDeclare>\n"
      "<ProtoDeclare name=\"B\"><ProtoInterface/><ProtoBody><ProtoInstance name=\"A\"/>"
      "<ProtoInstance name=\"B\"/></ProtoBody></ProtoDeclare>\n"
      "<ProtoInstance name=\"B\"/>\n"
      "</Scene></X3D>\n";
  const auto s2 = x3d::Scene::loadMemory(viaB, "b.x3d", {});
  // Scene, B, its A and A's Group, and the inner B kept unexpanded: 5 nodes, one warning at the
  // inner B (line 4, after `<ProtoDeclare name="B"><ProtoInterface/><ProtoBody>` = 51 columns and
  // `<ProtoInstance name="A"/>` = 25).
  EXPECT_EQ(s2->allNodes().size(), 5u);
  EXPECT_NE(s2->diagnostics.format().find("b.x3d:4:77: warning: ProtoInstance 'B' inside the body of its own"),
            std::string::npos)
      << s2->diagnostics.format();
}

TEST(X3dWorstCase, NestedPrototypesCountTowardsTheNodeLimitWhileTheyAreBuilt) {
  // N(0) = 2 (the instance and its Group); N(i) = 2 + 3 N(i-1): 8, 26, 80, 242, 728 for P5, plus
  // the Scene: 729 nodes.
  const std::string text = nestedPrototypes(5);
  x3d::LoadOptions lo;
  lo.expansion.maxNodes = 729;
  const auto scene = x3d::Scene::loadMemory(text, "p.x3d", lo);
  EXPECT_EQ(scene->allNodes().size(), 729u);
  lo.expansion.maxNodes = 728;
  try {
    x3d::Scene::loadMemory(text, "p.x3d", lo);
    FAIL() << "729 nodes passed a limit of 728";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.rule, "limit");
    // The last node made is the Group of the last P0's body (line 3), six prototypes deep.
    EXPECT_EQ(e.diagnostic.line, 3);
    EXPECT_NE(std::string(e.what()).find("the scene grows past 728 nodes while prototype instances are expanded "
                                         "(here in the body of 'P0', 6 prototypes deep)"),
              std::string::npos)
        << e.what();
  }
  // P20 would make about 3^21 / 2 = 5 * 10^9 nodes; refused after the first 10,000.
  lo.expansion.maxNodes = 10'000;
  EXPECT_THROW(x3d::Scene::loadMemory(nestedPrototypes(20), "p20.x3d", lo), InputError);
}

TEST(X3dWorstCase, LongAttributeListsCostLinearTime) {
  TempDir dir;
  const double convertGrowth = growthRatio([&](int n) { convert(dir, longAttributeLists(n)); }, 1500);
  const double validateGrowth = growthRatio([&](int n) { validateText(longAttributeLists(n)); }, 1500);
  EXPECT_LT(convertGrowth, kLinearGrowthBound);
  EXPECT_LT(validateGrowth, kLinearGrowthBound);
  std::printf("growth n -> 8n: convert %.1f, validate %.1f\n", convertGrowth, validateGrowth);
}

TEST(X3dWorstCase, ManyUsedSiblingsCostLinearTime) {
  TempDir dir;
  const double convertGrowth = growthRatio([&](int n) { convert(dir, manyUsedSiblings(n)); }, 300);
  const double validateGrowth = growthRatio([&](int n) { validateText(manyUsedSiblings(n)); }, 300);
  EXPECT_LT(convertGrowth, kLinearGrowthBound);
  EXPECT_LT(validateGrowth, kLinearGrowthBound);
  std::printf("growth n -> 8n: convert %.1f, validate %.1f\n", convertGrowth, validateGrowth);
}

TEST(X3dWorstCase, ManyJointsAndRoutesCostLinearTime) {
  TempDir dir;
  const double convertGrowth = growthRatio([&](int n) { convert(dir, manyJointsAndRoutes(n)); }, 150);
  const double validateGrowth = growthRatio([&](int n) { validateText(manyJointsAndRoutes(n)); }, 150);
  EXPECT_LT(convertGrowth, kLinearGrowthBound);
  EXPECT_LT(validateGrowth, kLinearGrowthBound);
  std::printf("growth n -> 8n: convert %.1f, validate %.1f\n", convertGrowth, validateGrowth);
}

TEST(X3dWorstCase, PrimitivesCountAsTheVerticesTheyBecome) {
  // 3 Spheres (400 each, an upper bound of the 325 they tessellate to), USEd 4 times: 4,800.
  const std::string text = humanoid(
      "<Group DEF=\"S\"><Shape><Sphere/></Shape><Shape><Sphere/></Shape><Shape><Sphere/></Shape></Group>"
      "<Group USE=\"S\"/><Group USE=\"S\"/><Group USE=\"S\"/>");
  x3d::LoadOptions lo;
  lo.expansion.maxVertices = 4800;
  EXPECT_NO_THROW(x3d::Scene::loadMemory(text, "s.x3d", lo));
  lo.expansion.maxVertices = 4799;
  try {
    x3d::Scene::loadMemory(text, "s.x3d", lo);
    FAIL() << "4,800 vertices passed a limit of 4,799";
  } catch (const InputError& e) {
    // the first USE alone repeats 1,200: not over the limit, so the scene is named
    EXPECT_NE(std::string(e.what()).find("the scene has 4800 vertices"), std::string::npos) << e.what();
  }
}

TEST(X3dWorstCase, AHugeRotationAngleAddsAHandfulOfKeys) {
  // keyValue angle 10^12 rad between two keys of a 10^9 s clip: X3D interpolates along the shortest
  // path between the two orientations (at most pi), so resampling at 0.1 rad steps adds at most
  // ceil(pi / 0.1) = 32 keys, not 10^13.
  TempDir dir;
  const std::string path = dir.path() + "/angle.x3d";
  writeText(
      path,
      humanoid(
          "<Shape><Box/></Shape>", "<HAnimJoint DEF=\"hanim_l_hip\" name=\"l_hip\" center=\"0.1 0.9 0\"/>",
          "<HAnimJoint USE=\"hanim_l_hip\" containerField=\"joints\"/>",
          "<TimeSensor DEF=\"T\" cycleInterval=\"1e9\"/>\n"
          "<OrientationInterpolator DEF=\"R\" key=\"0 1\" keyValue=\"0 1 0 0 0 1 0 1e12\"/>\n"
          "<ROUTE fromNode=\"T\" fromField=\"fraction_changed\" toNode=\"R\" toField=\"set_fraction\"/>\n"
          "<ROUTE fromNode=\"R\" fromField=\"value_changed\" toNode=\"hanim_l_hip\" toField=\"set_rotation\"/>\n"));
  Diagnostics d;
  const x3d::Conversion c = x3d::convertX3d(path, {}, d);
  ASSERT_EQ(c.summary.clips.size(), 1u) << d.format();
  EXPECT_GE(c.summary.clips[0].keys, 2u);
  EXPECT_LE(c.summary.clips[0].keys, 2u + 32u);
}
