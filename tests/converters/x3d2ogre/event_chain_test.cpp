// Event chains between a TimeSensor and a joint (docs/x3d2ogre.md "Clips"): time warps through
// ScalarInterpolators (a step stays a step), warps in series, interpolator keys that do not span
// 0..1 (X3D holds the first and last values), a TimeSensor that drives two humanoids, and a
// Script whose animation cannot be converted. Each expected angle is worked out by hand in the
// comments and checked on what OGRE itself plays: x3d2ogre --binary, then libOgreMain.
#include "converters/x3d2ogre/conversion.h"
#include "tests/converters/support/x3d_evaluator.h"
#include "tests/support/ogre_oracle.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace hanim;
using namespace hanim::test;

namespace {

const std::string kTool = std::string(HANIM_BINARY_DIR) + "/converters/x3d2ogre";

/// A humanoid whose l_shoulder turns about +X by whatever `animation` routes to J_shoulder.
std::string figure(const std::string& animation) {
  return R"(<?xml version='1.0' encoding='UTF-8'?>
<X3D profile='Immersive' version='4.0'><Scene>
<HAnimHumanoid DEF='hanim_fig' name='fig' version='2.0'>
  <HAnimJoint DEF='J_root' containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimJoint DEF='J_shoulder' name='l_shoulder' center='0.2 1.4 0'/>
  </HAnimJoint>
</HAnimHumanoid>
)" + animation +
         "\n</Scene></X3D>\n";
}

struct Played {
  TempDir dir;
  RunResult run;
  /// The angle (radians) of l_shoulder's model-space rotation about +X as OGRE plays `clip` at t.
  double angle(const std::string& clip, float t) {
    OgreOracle ogre(dir.file("out"));
    for (const OgreBone& b : ogre.pose("fig.skeleton", {{clip, t, 1.0f}}))
      if (b.name == "l_shoulder") {
        const glm::dquat q = b.orientation.w < 0 ? -b.orientation : b.orientation;
        const double a = 2 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), q.w);
        EXPECT_NEAR(std::abs(q.y) + std::abs(q.z), 0.0, 1e-6) << "not about X";
        return q.x >= 0 ? a : -a;
      }
    ADD_FAILURE() << "no bone l_shoulder";
    return NAN;
  }
};

std::unique_ptr<Played> play(const std::string& animation) {
  auto p = std::make_unique<Played>();
  writeText(p->dir.file("fig.x3d"), figure(animation));
  p->run = run({kTool, p->dir.file("fig.x3d"), "-o", p->dir.file("out"), "--binary"});
  EXPECT_EQ(p->run.exitCode, 0) << p->run.err;
  return p;
}

}  // namespace

// S: key 0 .5 .5 1, value 0 0 1 1 — the first half of the cycle holds 0, the second half 1.
// O: 0 -> 1.2 rad. So t < 2 s: 0; t >= 2 s: 1.2 rad (cycle 4 s), with no ramp in between.
TEST(EventChain, SteppedTimeWarpStaysAStep) {
  auto p = play(R"(<TimeSensor DEF='T' cycleInterval='4' loop='true'/>
<ScalarInterpolator DEF='S' key='0 0.5 0.5 1' keyValue='0 0 1 1'/>
<OrientationInterpolator DEF='O' key='0 1' keyValue='1 0 0 0, 1 0 0 1.2'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='S' toField='set_fraction'/>
<ROUTE fromNode='S' fromField='value_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='J_shoulder' toField='set_rotation'/>)");
  EXPECT_NEAR(p->angle("T", 1.0f), 0.0, 1e-5);
  EXPECT_NEAR(p->angle("T", 1.99f), 0.0, 1e-5);
  EXPECT_NEAR(p->angle("T", 2.01f), 1.2, 1e-5);
  EXPECT_NEAR(p->angle("T", 3.5f), 1.2, 1e-5);
}

// S maps f to u = 0.25 + 0.5 f; O rises 0 -> 1 rad over u in [0, 0.5] (2u rad), then holds 1.
// So the angle is 0.5 + t/4 until u = 0.5 (f = 0.5, t = 2 s), then 1: t = 0: 0.5; 1: 0.75; 2: 1; 3: 1.
TEST(EventChain, RemappingWarpCrossesTheInterpolatorsKey) {
  auto p = play(R"(<TimeSensor DEF='T' cycleInterval='4'/>
<ScalarInterpolator DEF='S' key='0 1' keyValue='0.25 0.75'/>
<OrientationInterpolator DEF='O' key='0 0.5 1' keyValue='1 0 0 0, 1 0 0 1, 1 0 0 1'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='S' toField='set_fraction'/>
<ROUTE fromNode='S' fromField='value_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='J_shoulder' toField='set_rotation'/>)");
  EXPECT_NEAR(p->angle("T", 0.0f), 0.5, 1e-5);
  EXPECT_NEAR(p->angle("T", 1.0f), 0.75, 1e-5);
  EXPECT_NEAR(p->angle("T", 2.0f), 1.0, 1e-5);
  EXPECT_NEAR(p->angle("T", 3.0f), 1.0, 1e-5);
}

// Two warps in series: S1 reverses (u1 = 1 - f), S2 bends (0 -> 0.8 over [0, .5], -> 1 over
// [.5, 1]); O is the identity in radians (u -> u rad about X). f in [0, .5]: 1 - 0.4 f;
// f in [.5, 1]: 1.6 (1 - f). Cycle 4 s: t = 1 (f .25): 0.9; t = 2: 0.8; t = 3 (f .75): 0.4.
TEST(EventChain, WarpsInSeries) {
  auto p = play(R"(<TimeSensor DEF='T' cycleInterval='4'/>
<ScalarInterpolator DEF='S1' key='0 1' keyValue='1 0'/>
<ScalarInterpolator DEF='S2' key='0 0.5 1' keyValue='0 0.8 1'/>
<OrientationInterpolator DEF='O' key='0 1' keyValue='1 0 0 0, 1 0 0 1'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='S1' toField='set_fraction'/>
<ROUTE fromNode='S1' fromField='value_changed' toNode='S2' toField='set_fraction'/>
<ROUTE fromNode='S2' fromField='value_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='J_shoulder' toField='set_rotation'/>)");
  EXPECT_NEAR(p->angle("T", 0.0f), 1.0, 1e-5);
  EXPECT_NEAR(p->angle("T", 1.0f), 0.9, 1e-5);
  EXPECT_NEAR(p->angle("T", 2.0f), 0.8, 1e-5);
  EXPECT_NEAR(p->angle("T", 3.0f), 0.4, 1e-5);
  EXPECT_NEAR(p->angle("T", 4.0f), 0.0, 1e-5);
}

// Keys 0.2 .. 0.8 only: X3D holds 0 before 0.2 and 1 rad after 0.8; in between (f - 0.2) / 0.6 rad.
// OGRE must not swing back towards the first key over the last 20 % of the cycle.
TEST(EventChain, KeysThatDoNotSpanTheCycleHoldTheirEnds) {
  auto p = play(R"(<TimeSensor DEF='T' cycleInterval='1'/>
<OrientationInterpolator DEF='O' key='0.2 0.8' keyValue='1 0 0 0, 1 0 0 1'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='J_shoulder' toField='set_rotation'/>)");
  EXPECT_NEAR(p->angle("T", 0.1f), 0.0, 1e-5);
  EXPECT_NEAR(p->angle("T", 0.5f), 0.5, 1e-5);
  EXPECT_NEAR(p->angle("T", 0.9f), 1.0, 1e-5);
  EXPECT_NEAR(p->angle("T", 0.97f), 1.0, 1e-5);
}

// A Script between the TimeSensor and the interpolator is not run: one warning names it and the
// joint field whose animation is lost, and the clip is not made up.
TEST(EventChain, AScriptInTheChainIsNamedWithWhatIsLost) {
  auto p = play(R"(<TimeSensor DEF='T' cycleInterval='1'/>
<Script DEF='Ease'><field accessType='inputOnly' name='set_fraction' type='SFFloat'/>
  <field accessType='outputOnly' name='value_changed' type='SFFloat'/></Script>
<OrientationInterpolator DEF='O' key='0 1' keyValue='1 0 0 0, 1 0 0 1'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='Ease' toField='set_fraction'/>
<ROUTE fromNode='Ease' fromField='value_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='J_shoulder' toField='set_rotation'/>)");
  EXPECT_NE(p->run.err.find("Script 'Ease' ignored (scripts are not run); it drives the rotation of joint "
                            "'l_shoulder' through ROUTEs, so that animation is not converted [x3d.lost]"),
            std::string::npos)
      << p->run.err;
  OgreOracle ogre(p->dir.file("out"));
  EXPECT_TRUE(ogre.animations("fig.skeleton").empty());
}

// One TimeSensor, two humanoids: each gets a clip from it (the normalised document says so), and
// a stylesheet choosing the second humanoid converts its clip.
TEST(EventChain, ATimeSensorDrivesTwoHumanoids) {
  TempDir dir;
  writeText(dir.file("two.x3d"), R"(<?xml version='1.0' encoding='UTF-8'?>
<X3D profile='Immersive' version='4.0'><Scene>
<HAnimHumanoid DEF='hanim_A' name='A' version='2.0'>
  <HAnimJoint DEF='A_root' containerField='skeleton' name='humanoid_root' center='0 1 0'/>
</HAnimHumanoid>
<HAnimHumanoid DEF='hanim_B' name='B' version='2.0'>
  <HAnimJoint DEF='B_root' containerField='skeleton' name='humanoid_root' center='2 1 0'/>
</HAnimHumanoid>
<TimeSensor DEF='T' cycleInterval='1'/>
<OrientationInterpolator DEF='O' key='0 1' keyValue='0 1 0 0, 0 1 0 1'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='O' toField='set_fraction'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='A_root' toField='set_rotation'/>
<ROUTE fromNode='O' fromField='value_changed' toNode='B_root' toField='set_rotation'/>
</Scene></X3D>
)");
  Diagnostics d;
  const std::string view = x3d::normalizedDocument(dir.file("two.x3d"), {}, d);
  EXPECT_NE(view.find("<h:clip humanoid=\"0\" index=\"0\""), std::string::npos) << view;
  EXPECT_NE(view.find("<h:clip humanoid=\"1\" index=\"0\""), std::string::npos) << view;
  ::mkdir(dir.file("xsl").c_str(), 0755);
  const std::string xslt = std::string(HANIM_SOURCE_DIR) + "/xslt";
  for (const std::string& f : listDir(xslt)) writeText(dir.file("xsl/" + f), readText(xslt + "/" + f));
  std::string sk = readText(dir.file("xsl/skeleton.xsl"));
  const std::string first = "(/X3D/Scene/HAnimHumanoid)[1]";
  ASSERT_NE(sk.find(first), std::string::npos);
  sk.replace(sk.find(first), first.size(), "(/X3D/Scene/HAnimHumanoid)[2]");
  writeText(dir.file("xsl/skeleton.xsl"), sk);
  x3d::ConvertOptions o;
  o.xsltDir = dir.file("xsl");
  Diagnostics d2;
  const x3d::Conversion c = x3d::convertX3d(dir.file("two.x3d"), o, d2);
  EXPECT_EQ(c.summary.humanoid, "B");
  ASSERT_EQ(c.skeleton.clips.size(), 1u);
  EXPECT_EQ(c.skeleton.clips[0].name, "T");
  EXPECT_NEAR(c.skeleton.skeleton.bones[0].bind.translation.x, 2.0f, 1e-6);
}

// The independent evaluator of the tests (tests/converters/support/x3d_evaluator.h) follows the
// same chains with its own maths: a stepped warp on the elbow, two warps in series and keys that
// stop short of the cycle on the shoulder. OGRE's joint positions equal its positions at times
// away from the step, within 1e-4 of the figure's height.
TEST(EventChain, TheIndependentEvaluatorFollowsTheSameChains) {
  TempDir dir;
  const std::string file = dir.file("arm.x3d");
  writeText(file, R"(<?xml version='1.0' encoding='UTF-8'?>
<X3D profile='Immersive' version='4.0'><Scene>
<HAnimHumanoid DEF='hanim_arm' name='arm' version='2.0'>
  <HAnimJoint DEF='J_root' containerField='skeleton' name='humanoid_root' center='0 1 0'>
    <HAnimJoint DEF='J_shoulder' name='l_shoulder' center='0.2 1.4 0'>
      <HAnimJoint DEF='J_elbow' name='l_elbow' center='0.2 1.1 0'>
        <HAnimJoint DEF='J_wrist' name='l_radiocarpal' center='0.2 0.85 0'/>
      </HAnimJoint>
    </HAnimJoint>
  </HAnimJoint>
</HAnimHumanoid>
<TimeSensor DEF='T' cycleInterval='3' loop='true'/>
<ScalarInterpolator DEF='S1' key='0 1' keyValue='1 0'/>
<ScalarInterpolator DEF='S2' key='0 0.5 1' keyValue='0 0.8 1'/>
<OrientationInterpolator DEF='Shoulder' key='0.1 0.6 0.9' keyValue='1 0 0 0, 1 0 0 -0.9, 0 0 1 0.4'/>
<ScalarInterpolator DEF='Step' key='0 0.4 0.4 1' keyValue='0 0.2 0.7 1'/>
<OrientationInterpolator DEF='Elbow' key='0 1' keyValue='1 0 0 0, 1 0 0 -1.4'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='S1' toField='set_fraction'/>
<ROUTE fromNode='S1' fromField='value_changed' toNode='S2' toField='set_fraction'/>
<ROUTE fromNode='S2' fromField='value_changed' toNode='Shoulder' toField='set_fraction'/>
<ROUTE fromNode='Shoulder' fromField='value_changed' toNode='J_shoulder' toField='set_rotation'/>
<ROUTE fromNode='T' fromField='fraction_changed' toNode='Step' toField='set_fraction'/>
<ROUTE fromNode='Step' fromField='value_changed' toNode='Elbow' toField='set_fraction'/>
<ROUTE fromNode='Elbow' fromField='value_changed' toNode='J_elbow' toField='set_rotation'/>
</Scene></X3D>
)");
  const RunResult r = run({kTool, file, "-o", dir.file("out"), "--binary"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  X3dEvaluator x3d(file);
  ASSERT_EQ(x3d.clips().size(), 1u);
  OgreOracle ogre(dir.file("out"));
  const double tol = 1e-4 * std::max(x3d.height(), 1.0);
  for (double t : {0.0, 0.3, 0.7, 1.1, 1.19, 1.21, 1.6, 2.2, 2.6, 2.95, 3.0}) {
    const auto bones = ogre.pose("arm.skeleton", {{"T", float(t), 1.0f}});
    const auto expect = x3d.jointPositions(0, t);
    ASSERT_EQ(bones.size(), expect.size());
    for (size_t j = 0; j < bones.size(); ++j)
      EXPECT_NEAR(glm::length(bones[j].position - expect[j]), 0.0, tol) << "t=" << t << " " << x3d.joints()[j].name;
  }
  // The evaluator is not blind: the wrist moves between two of those times.
  EXPECT_GT(glm::length(x3d.jointPositions(0, 0.3)[3] - x3d.jointPositions(0, 2.2)[3]), 0.1);
}
