// The clip library read back from the committed X3D files (pha-spec R3.7, R3.8, §8).
// Poses are computed with core's forward kinematics (Skeleton::toModel) from the file's joint
// centres and interpolator keys, independently of the generator's own kinematics.
#include "tests/samples/sample_x3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

namespace hanim::test {
namespace {

const std::string kPrograms = std::string(HANIM_SOURCE_DIR) + "/samples/programs/";
const char* kClipFiles[] = {"feet_movements1/Steps.x3d",
                            "feet_movements2/Cool_Steps.x3d",
                            "basic_movements/Turn_Steps.x3d",
                            "basic_movements/turn_clips.x3d",
                            "running/Run.x3d",
                            "jumping/Jump.x3d",
                            "arm_movements/Arms.x3d",
                            "body_movements/Body.x3d",
                            "exercises/Exercises.x3d"};

const SampleClip& clip(const SampleFile& f, const std::string& name) {
  for (const auto& c : f.clips)
    if (c.name == name) return c;
  throw std::runtime_error("no clip " + name);
}

double degrees(double radians) { return radians * 180.0 / M_PI; }

// Largest joint-rotation difference between key a of clip A and key b of clip B, degrees; the
// root's rotation is skipped when `skipRoot` (its yaw accumulates as root motion, §8).
double poseGap(const SampleClip& A, size_t a, const SampleClip& B, size_t b, bool skipRoot) {
  double worst = 0.0;
  auto rot = [](const SampleClip& c, const std::string& j, size_t k) {
    auto it = c.rotations.find(j);
    return it == c.rotations.end() ? glm::dquat(1, 0, 0, 0) : it->second.at(k);
  };
  std::set<std::string> joints;
  for (const auto& [j, q] : A.rotations) joints.insert(j);
  for (const auto& [j, q] : B.rotations) joints.insert(j);
  for (const auto& j : joints) {
    if (skipRoot && j == "humanoid_root") continue;
    worst = std::max(worst, degrees(angleBetween(rot(A, j, a), rot(B, j, b))));
  }
  return worst;
}

TEST(SampleClips, EveryFileHasClipsAndOnlyTheRootTranslates) {
  for (const char* file : kClipFiles) {
    SCOPED_TRACE(file);
    const SampleFile f = readSample(kPrograms + file);
    ASSERT_FALSE(f.clips.empty());
    EXPECT_EQ(f.joints.size(), 71u);  // authored on the LOA2 skeleton
    for (const auto& c : f.clips) {
      EXPECT_GT(c.cycleInterval, 0.0) << c.name;
      EXPECT_GE(c.keys.size(), 2u) << c.name;
      for (const auto& j : c.translatedJoints) EXPECT_EQ(j, "humanoid_root") << c.name << " [R3.7]";
    }
  }
}

TEST(SampleClips, HalvesJoinSeamlesslyAndCyclesLoop) {
  // A walk half's last pose is the other half's first pose, and the cycle closes (within 0.5°).
  struct Pair {
    const char* file;
    const char* a;
    const char* b;
    bool skipRoot;
  };
  const Pair pairs[] = {{"feet_movements1/Steps.x3d", "left_step", "right_step", false},
                        {"feet_movements2/Cool_Steps.x3d", "left_step", "right_step", false},
                        {"running/Run.x3d", "left_run_step", "right_run_step", false},
                        {"basic_movements/turn_clips.x3d", "turn_left_half", "turn_left_half", true},
                        {"basic_movements/turn_clips.x3d", "turn_right_half", "turn_right_half", true},
                        {"body_movements/Body.x3d", "idle", "idle", false},
                        {"exercises/Exercises.x3d", "arm_circles", "arm_circles", false},
                        {"arm_movements/Arms.x3d", "left_arm_swing", "left_arm_swing", false},
                        {"arm_movements/Arms.x3d", "right_arm_swing", "right_arm_swing", false}};
  for (const Pair& p : pairs) {
    SCOPED_TRACE(std::string(p.file) + " " + p.a + " -> " + p.b);
    const SampleFile f = readSample(kPrograms + p.file);
    const SampleClip& A = clip(f, p.a);
    const SampleClip& B = clip(f, p.b);
    EXPECT_LT(poseGap(A, A.keys.size() - 1, B, 0, p.skipRoot), 0.5);
    EXPECT_LT(poseGap(B, B.keys.size() - 1, A, 0, p.skipRoot), 0.5);
    if (!A.rootTranslation.empty() && !B.rootTranslation.empty()) {
      // Height is absolute (§8): it must match across the joint; x and z accumulate.
      EXPECT_NEAR(A.rootTranslation.back().y, B.rootTranslation.front().y, 0.002);
      EXPECT_NEAR(B.rootTranslation.back().y, A.rootTranslation.front().y, 0.002);
    }
  }
}

TEST(SampleClips, OneShotMovesStartAndEndInTheDefaultPose) {
  // R3.8: frame 0 is the default pose where that makes sense; the turns end turned (root yaw).
  struct One {
    const char* file;
    const char* clip;
    double endYaw;  // degrees about +Y at the last key
  };
  const One ones[] = {{"jumping/Jump.x3d", "jump", 0},
                      {"body_movements/Body.x3d", "squat", 0},
                      {"body_movements/Body.x3d", "bow", 0},
                      {"arm_movements/Arms.x3d", "wave", 0},
                      {"exercises/Exercises.x3d", "side_bend_left", 0},
                      {"exercises/Exercises.x3d", "knee_raise_right", 0},
                      {"basic_movements/Turn_Steps.x3d", "turn_left", 90},
                      {"basic_movements/Turn_Steps.x3d", "turn_right", -90},
                      {"basic_movements/turn_clips.x3d", "turn_left_half", 45}};
  for (const One& o : ones) {
    SCOPED_TRACE(std::string(o.file) + " " + o.clip);
    const SampleFile f = readSample(kPrograms + o.file);
    const SampleClip& c = clip(f, o.clip);
    for (const auto& [joint, q] : c.rotations) {
      EXPECT_LT(degrees(angleBetween(q.front(), glm::dquat(1, 0, 0, 0))), 0.5) << joint << " first key";
      const glm::dquat end = joint == "humanoid_root" ? glm::angleAxis(glm::radians(o.endYaw), glm::dvec3(0, 1, 0))
                                                      : glm::dquat(1, 0, 0, 0);
      EXPECT_LT(degrees(angleBetween(q.back(), end)), 0.5) << joint << " last key";
    }
    if (!c.rootTranslation.empty()) {
      EXPECT_LT(glm::length(c.rootTranslation.front()), 0.001);
      EXPECT_LT(glm::length(c.rootTranslation.back()), 0.001);
    }
  }
}

// Sole points of one foot in the default pose, from the file's own joints and sites: under the
// heel (below the ankle, 4 cm behind it), under the ball of the foot (below the
// metatarsophalangeal joint) and under the toe-tip site; each with the bone that carries it.
struct SolePoint {
  int bone;
  glm::dvec3 rest;
};
std::vector<SolePoint> sole(const SampleFile& f, const std::string& s) {
  const SampleJoint& ankle = f.joints[size_t(f.find(s + "talocrural"))];
  const SampleJoint& ball = f.joints[size_t(f.find(s + "metatarsophalangeal_2"))];
  const glm::dvec3 tip = f.sites.at(s + "tarsal_distal_phalanx_2_tip");
  return {{f.find(s + "talocrural"), {ankle.center.x, 0.0, ankle.center.z - 0.04}},
          {f.find(s + "tarsometatarsal_2"), {ball.center.x, 0.0, ball.center.z}},
          {f.find(s + "tarsal_distal_interphalangeal_2"), {tip.x, 0.0, tip.z}}};
}

glm::dvec3 world(const std::vector<Transform>& model, const SampleFile& f, const SolePoint& p) {
  const Transform& m = model[size_t(p.bone)];
  return glm::dvec3(m.translation) + glm::dquat(m.rotation) * (p.rest - f.joints[size_t(p.bone)].center);
}

TEST(SampleClips, WalkStanceFootDoesNotSlideAndNoFootSinks) {
  // In left_step the left foot swings, so the right foot stands on the ground throughout (and
  // the other way round). Its ball-of-foot point may not drift more than 2 cm horizontally over
  // the half-cycle, root motion applied (the clip's own root track).
  for (const char* file : {"feet_movements1/Steps.x3d", "feet_movements2/Cool_Steps.x3d"}) {
    const SampleFile f = readSample(kPrograms + file);
    const Skeleton skel = f.skeleton();
    for (const char* name : {"left_step", "right_step"}) {
      SCOPED_TRACE(std::string(file) + " " + name);
      const SampleClip& c = clip(f, name);
      const std::string stance = std::string(name) == "left_step" ? "r_" : "l_";
      const SolePoint ball = sole(f, stance)[1];
      glm::dvec3 first{0.0};
      double drift = 0.0, lowest = 1.0;
      for (size_t k = 0; k < c.keys.size(); ++k) {
        const auto model = skel.toModel(keyPose(f, c, k));
        const glm::dvec3 p = world(model, f, ball);
        if (k == 0) first = p;
        drift = std::max(drift, glm::length(glm::dvec2(p.x - first.x, p.z - first.z)));
        for (const char* side : {"l_", "r_"})
          for (const SolePoint& s : sole(f, side)) lowest = std::min(lowest, world(model, f, s).y);
      }
      std::printf("  %s %s: stance ball drift %.4f m, lowest sole point %.4f m\n", file, name, drift, lowest);
      EXPECT_LT(drift, 0.02);
      EXPECT_GT(lowest, -0.005) << "a foot sinks into the floor";
      EXPECT_LT(lowest, 0.005) << "both feet in the air in a walk";
    }
  }
}

TEST(SampleClips, NoFootSinksInAnyClip) {
  for (const char* file : kClipFiles) {
    const SampleFile f = readSample(kPrograms + file);
    const Skeleton skel = f.skeleton();
    for (const auto& c : f.clips) {
      double lowest = 1.0;
      for (size_t k = 0; k < c.keys.size(); ++k) {
        const auto model = skel.toModel(keyPose(f, c, k));
        for (const char* side : {"l_", "r_"})
          for (const SolePoint& s : sole(f, side)) lowest = std::min(lowest, world(model, f, s).y);
      }
      EXPECT_GT(lowest, -0.01) << file << " " << c.name;
    }
  }
}

// Anatomical limits, degrees, on the rotation vector (axis * angle) of each joint in the
// humanoid's axes (+X left, +Y up, +Z front). Negative X on a hip or shoulder swings the limb
// forward (flexion); positive X bends a knee; negative X bends an elbow. Sources: AAOS normal
// ranges of motion (hip flexion 120, extension 30; knee flexion 135-150; ankle dorsiflexion 20,
// plantar flexion 50, and up to ~40 dorsiflexion when weight-bearing (lunge, squat); shoulder flexion 180, extension
// 60, abduction 180; elbow flexion 150; trunk lateral bend ~35 and rotation ~45 summed over the spine).
struct Limit {
  const char* joint;                    // without the l_/r_ prefix for paired joints
  double xmin, xmax, ymax, zmin, zmax;  // z limits for the left side; mirrored for the right
};
const Limit kLimits[] = {
    {"humanoid_root", -45, 45, 360, -20, 20},
    {"sacroiliac", -15, 15, 15, -15, 15},
    {"vl5", -30, 45, 45, -35, 35},
    {"vl3", -20, 20, 20, -20, 20},
    {"vl1", -20, 20, 20, -20, 20},
    {"vt10", -20, 20, 20, -20, 20},
    {"vc4", -30, 30, 30, -30, 30},
    {"vc2", -30, 30, 30, -30, 30},
    {"skullbase", -40, 40, 60, -30, 30},
    {"hip", -125, 30, 45, -30, 45},
    {"knee", -2, 150, 10, -10, 10},
    {"talocrural", -40, 50, 20, -25, 25},
    {"metatarsophalangeal_2", -70, 40, 10, -10, 10},
    {"shoulder", -180, 60, 90, -30, 180},
    {"elbow", -150, 2, 90, -10, 10},
    {"radiocarpal", -80, 80, 10, -30, 30},
};

TEST(SampleClips, NoJointLeavesItsAnatomicalRange) {
  for (const char* file : kClipFiles) {
    const SampleFile f = readSample(kPrograms + file);
    for (const auto& c : f.clips)
      for (const auto& [joint, keys] : c.rotations) {
        const bool right = joint.rfind("r_", 0) == 0;
        const std::string base = joint.rfind("l_", 0) == 0 || right ? joint.substr(2) : joint;
        const Limit* limit = nullptr;
        for (const Limit& l : kLimits)
          if (base == l.joint) limit = &l;
        ASSERT_NE(limit, nullptr) << file << " " << c.name << " animates " << joint
                                  << ", which has no limit in the table";
        for (size_t k = 0; k < keys.size(); ++k) {
          const AxisAngle a = toAxisAngle(keys[k]);
          glm::dvec3 v = a.axis * degrees(a.angle);
          if (right) v.z = -v.z, v.y = -v.y;  // mirror to the left side
          SCOPED_TRACE(std::string(file) + " " + c.name + " " + joint + " key " + std::to_string(k));
          EXPECT_GE(v.x, limit->xmin);
          EXPECT_LE(v.x, limit->xmax);
          EXPECT_LE(std::fabs(v.y), limit->ymax);
          EXPECT_GE(v.z, limit->zmin);
          EXPECT_LE(v.z, limit->zmax);
        }
      }
  }
}

}  // namespace
}  // namespace hanim::test
